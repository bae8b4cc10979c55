#include "host_sim/flash_emulator/flash_emulator.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace mht::sim {

using storage::FlashResult;
using storage::kErasedByte;
using storage::kPhraseBytes;
using storage::kSectorBytes;

FlashEmulator::FlashEmulator(std::string path, uint32_t sector_count)
    : path_(std::move(path)),
      image_(size_t{sector_count} * kSectorBytes, kErasedByte),
      erase_cycles_(sector_count, 0u) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT, 0644);
    if (fd_ < 0) throw std::runtime_error("flash emulator: cannot open " + path_ + ": " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd_, &st) == 0 && static_cast<size_t>(st.st_size) == image_.size()) {
        if (::pread(fd_, image_.data(), image_.size(), 0) != static_cast<ssize_t>(image_.size())) {
            throw std::runtime_error("flash emulator: short read of " + path_);
        }
    } else {
        if (::ftruncate(fd_, 0) != 0) throw std::runtime_error("flash emulator: cannot truncate " + path_);
        write_through(0, static_cast<uint32_t>(image_.size()));
    }
}

FlashEmulator::~FlashEmulator() {
    if (fd_ >= 0) ::close(fd_);
}

void FlashEmulator::write_through(uint32_t offset, uint32_t n) {
    if (::pwrite(fd_, image_.data() + offset, n, offset) != static_cast<ssize_t>(n)) {
        throw std::runtime_error("flash emulator: short write to " + path_);
    }
}

void FlashEmulator::load_image(const std::vector<uint8_t>& image) {
    if (image.size() != image_.size()) throw std::invalid_argument("flash emulator: image size");
    image_ = image;
    write_through(0, static_cast<uint32_t>(image_.size()));
}

storage::FlashDevice FlashEmulator::device() {
    storage::FlashDevice d{};
    d.context = this;
    d.erase_sector = [](void* c, uint32_t sector) {
        return static_cast<FlashEmulator*>(c)->erase_sector(sector);
    };
    d.program_phrase = [](void* c, uint32_t address, const uint8_t* phrase) {
        return static_cast<FlashEmulator*>(c)->program_phrase(address, phrase);
    };
    d.read = [](void* c, uint32_t address, uint8_t* out, uint32_t n) {
        return static_cast<const FlashEmulator*>(c)->read(address, out, n);
    };
    return d;
}

void FlashEmulator::arm_power_cut(uint64_t operation, uint32_t progress, TornBits torn,
                                  uint64_t seed) {
    armed_ = true;
    cut_operation_ = operation;
    cut_progress_ = progress;
    torn_ = torn;
    rng_.seed(seed);
}

bool FlashEmulator::cut_now(uint32_t& progress) {
    const uint64_t index = operations_++;
    if (!armed_ || index != cut_operation_) return false;
    progress = cut_progress_;
    power_lost_ = true;
    return true;
}

uint8_t FlashEmulator::torn_cell(uint8_t before, uint8_t target) {
    const auto r = static_cast<uint8_t>(rng_());
    if (torn_ == TornBits::Arbitrary) return r;
    // Bits that differ got part of the charge change: each landed or not.
    const auto flipping = static_cast<uint8_t>(before ^ target);
    return static_cast<uint8_t>(before ^ (flipping & r));
}

FlashResult FlashEmulator::erase_sector(uint32_t sector) {
    if (power_lost_) return FlashResult::PowerLost;
    if (size_t{sector} * kSectorBytes >= image_.size()) return FlashResult::OutOfRange;
    const uint32_t base = sector * kSectorBytes;
    ++erase_cycles_[sector];
    uint32_t progress = 0;
    if (!cut_now(progress)) {
        std::memset(image_.data() + base, kErasedByte, kSectorBytes);
        write_through(base, kSectorBytes);
        return FlashResult::Ok;
    }
    for (uint32_t i = 0; i < kSectorBytes; ++i) {
        uint8_t& cell = image_[base + i];
        if (progress >= kEraseCutSteps - 1) {
            cell = kErasedByte;
        } else if (progress > 0) {
            // Progress 1..3: a quarter, half, three quarters of the cells torn, the rest erased
            // or untouched, so the sector mixes old data, 0xFF and noise.
            const uint32_t roll = static_cast<uint32_t>(rng_() % 4u);
            if (roll < progress) cell = torn_cell(cell, kErasedByte);
        }
    }
    write_through(base, kSectorBytes);
    return FlashResult::PowerLost;
}

FlashResult FlashEmulator::program_phrase(uint32_t address, const uint8_t* phrase) {
    if (power_lost_) return FlashResult::PowerLost;
    if (address % kPhraseBytes != 0) return FlashResult::Misaligned;
    if (size_t{address} + kPhraseBytes > image_.size()) return FlashResult::OutOfRange;
    for (uint32_t i = 0; i < kPhraseBytes; ++i) {
        if (image_[address + i] != kErasedByte) {
            ++operations_;
            return FlashResult::NotErased;
        }
    }
    uint32_t progress = kPhraseBytes;
    const bool cut = cut_now(progress);
    for (uint32_t i = 0; i < kPhraseBytes; ++i) {
        uint8_t& cell = image_[address + i];
        const auto target = static_cast<uint8_t>(cell & phrase[i]);  // programming clears bits only
        if (i < progress) {
            cell = target;
        } else if (i == progress) {
            cell = torn_cell(cell, target);
        }
    }
    write_through(address, kPhraseBytes);
    return cut ? FlashResult::PowerLost : FlashResult::Ok;
}

FlashResult FlashEmulator::read(uint32_t address, uint8_t* out, uint32_t n) const {
    if (size_t{address} + n > image_.size()) return FlashResult::OutOfRange;
    std::memcpy(out, image_.data() + address, n);
    return FlashResult::Ok;
}

}  // namespace mht::sim
