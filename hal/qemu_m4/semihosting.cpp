#include "hal/qemu_m4/semihosting.hpp"

namespace mht::qemu_m4 {
namespace {

enum Operation : uint32_t {
    kSysOpen = 0x01,
    kSysClose = 0x02,
    kSysWriteC = 0x03,
    kSysWrite0 = 0x04,
    kSysWrite = 0x05,
    kSysRead = 0x06,
    kSysGetCmdline = 0x15,
    kSysExitExtended = 0x20,
};
constexpr uint32_t kAdpStoppedApplicationExit = 0x20026;

uint32_t call(uint32_t op, const void* argument) {
    register uint32_t r0 __asm("r0") = op;
    register const void* r1 __asm("r1") = argument;
    __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

size_t length_of(const char* s) {
    size_t n = 0;
    while (s[n] != '\0') ++n;
    return n;
}

// tools/pil-bench passes four absolute paths: 291 characters from /work/<tree>, which a
// 256-byte buffer cut short (the bench then saw an odd argument count and printed its usage).
char command_buffer[1024];

}  // namespace

void write_text(const char* text) { call(kSysWrite0, text); }

void write_char(char c) { call(kSysWriteC, &c); }

void write_u64(uint64_t value) {
    char digits[21];
    int i = 20;
    digits[i] = '\0';
    do {
        // libgcc's 64-bit division: fine here, this only prints results.
        digits[--i] = static_cast<char>('0' + static_cast<int>(value % 10u));
        value /= 10u;
    } while (value != 0u && i > 0);
    write_text(&digits[i]);
}

void write_u32(uint32_t value) { write_u64(value); }

void write_hex32(uint32_t value) {
    char text[11] = {'0', 'x'};
    for (int i = 0; i < 8; ++i) {
        const uint32_t nibble = (value >> (28 - 4 * i)) & 0xFu;
        text[2 + i] = static_cast<char>(nibble < 10u ? '0' + nibble : 'a' + nibble - 10u);
    }
    text[10] = '\0';
    write_text(text);
}

void exit(int status) {
    const uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<uint32_t>(status)};
    call(kSysExitExtended, block);
    for (;;) {
    }
}

int open_file(const char* path, FileMode mode) {
    const uint32_t block[3] = {reinterpret_cast<uint32_t>(path), static_cast<uint32_t>(mode),
                               static_cast<uint32_t>(length_of(path))};
    return static_cast<int>(call(kSysOpen, block));
}

size_t read_file(int handle, void* buffer, size_t bytes) {
    const uint32_t block[3] = {static_cast<uint32_t>(handle), reinterpret_cast<uint32_t>(buffer),
                               static_cast<uint32_t>(bytes)};
    const uint32_t not_read = call(kSysRead, block);
    return bytes - (not_read > bytes ? bytes : not_read);
}

size_t write_file(int handle, const void* buffer, size_t bytes) {
    const uint32_t block[3] = {static_cast<uint32_t>(handle), reinterpret_cast<uint32_t>(buffer),
                               static_cast<uint32_t>(bytes)};
    const uint32_t not_written = call(kSysWrite, block);
    return bytes - (not_written > bytes ? bytes : not_written);
}

void close_file(int handle) {
    const uint32_t block[1] = {static_cast<uint32_t>(handle)};
    call(kSysClose, block);
}

int command_line(const char** argv, int max_args) {
    uint32_t block[2] = {reinterpret_cast<uint32_t>(command_buffer), sizeof(command_buffer)};
    if (call(kSysGetCmdline, block) != 0) return 0;
    int argc = 0;
    char* p = command_buffer;
    while (*p != '\0' && argc < max_args) {
        while (*p == ' ') *p++ = '\0';
        if (*p == '\0') break;
        argv[argc++] = p;
        while (*p != '\0' && *p != ' ') ++p;
    }
    return argc;
}

}  // namespace mht::qemu_m4
