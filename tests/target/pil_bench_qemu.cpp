// PIL benchmark on the emulated Cortex-M4 (run by tools/pil-bench under -icount shift=0, so
// the virtual clock advances exactly 1 ns per instruction and one 25 MHz SysTick count is
// exactly 40 instructions). Prints "BENCH <key> <value>" lines:
//   <fn>_instructions       fixed-point sin/cos/atan2/sqrt/acos/reciprocal, Q16 mul/div:
//                           mean per call over kMathCalls inputs, minus the same loop calling
//                           an empty out-of-line function (so: what the call costs beyond
//                           an empty call)
//   <fn>f_instructions      the same for newlib's float functions on the FPU, for comparison
//   <T>_step_instructions   ControlStep<T>::run over a recorded run, mean and max per tick,
//                           T = fixed (Q16), float (FPU), double (software)
//   stack_bytes             stack high-water mark of the whole program (painting) while the
//                           Q16 step replays the recording; step_stack_bytes: the step alone
// Usage (QEMU command line): pil_bench INPUTS.bin
#include <cmath>
#include <type_traits>

#include "firmware/app/control_step.hpp"
#include "firmware/params/params.hpp"
#include "firmware/math/fixed_math.hpp"
#include "hal/qemu_m4/hal_qemu.hpp"
#include "hal/qemu_m4/semihosting.hpp"
#include "tests/target/pil/digest.hpp"
#include "tests/target/pil/step_words.hpp"
#include "toolchain/armv7m.hpp"
#include "toolchain/cortex_m4_runtime.hpp"

using namespace mht;
using namespace mht::qemu_m4;

namespace {

constexpr int kMathCalls = 4000;

void report(const char* key, uint32_t value) {
    write_text("BENCH ");
    write_text(key);
    write_text(" ");
    write_u32(value);
    write_text("\n");
}

// Tenths, to keep one decimal of a mean without printf.
void report_tenths(const char* key, uint64_t tenths) {
    write_text("BENCH ");
    write_text(key);
    write_text(" ");
    write_u64(tenths / 10u);
    write_text(".");
    write_char(static_cast<char>('0' + static_cast<int>(tenths % 10u)));
    write_text("\n");
}

// SysTick counts down; a measured interval is always far below 2^24 counts.
uint32_t counts_between(uint32_t start, uint32_t end) {
    return (start - end) & armv7m::kSysTickMask;
}

// ---- math functions ----
Q16 xs[kMathCalls];
Q16 ys[kMathCalls];
float fxs[kMathCalls];
float fys[kMathCalls];
volatile int32_t sink;
volatile float fsink;

__attribute__((noipa)) Q16 empty_unary(Q16 x) { return x; }
// One EOR, whatever the Q16 operators compile to (a Q16 add here would move the baseline
// whenever the add's own code changes).
__attribute__((noipa)) Q16 empty_binary(Q16 y, Q16 x) { return Q16::from_raw(y.raw() ^ x.raw()); }
__attribute__((noipa)) float empty_unary_f(float x) { return x; }
__attribute__((noipa)) float empty_binary_f(float y, float x) { return y + x; }
// The Q16 operators are inline; out of line here so they are measured like the functions.
// noipa (not just noinline): GCC must not see through a baseline and drop its call or the
// work feeding its arguments.
__attribute__((noipa)) Q16 q16_mul(Q16 a, Q16 b) { return a * b; }
__attribute__((noipa)) Q16 q16_div(Q16 a, Q16 b) { return a / b; }

template <class F>
__attribute__((noinline)) uint32_t time_unary(F f) {
    const uint32_t start = systick_count();
    for (int i = 0; i < kMathCalls; ++i) sink = f(xs[i]).raw();
    return counts_between(start, systick_count());
}
template <class F>
__attribute__((noinline)) uint32_t time_binary(F f) {
    const uint32_t start = systick_count();
    for (int i = 0; i < kMathCalls; ++i) sink = f(ys[i], xs[i]).raw();
    return counts_between(start, systick_count());
}
template <class F>
__attribute__((noinline)) uint32_t time_unary_f(F f) {
    const uint32_t start = systick_count();
    for (int i = 0; i < kMathCalls; ++i) fsink = f(fxs[i]);
    return counts_between(start, systick_count());
}
template <class F>
__attribute__((noinline)) uint32_t time_binary_f(F f) {
    const uint32_t start = systick_count();
    for (int i = 0; i < kMathCalls; ++i) fsink = f(fys[i], fxs[i]);
    return counts_between(start, systick_count());
}

void report_per_call(const char* key, uint32_t counts, uint32_t empty_counts) {
    const uint64_t instructions =
        uint64_t{counts > empty_counts ? counts - empty_counts : 0u} * kInstructionsPerSysTickCount;
    report_tenths(key, instructions * 10u / kMathCalls);
}

// Inputs over each function's working domain: x in [lo, hi] (Q16 raw), drawn from the same
// deterministic stream every run.
void fill_inputs(int32_t lo, int32_t hi, uint32_t seed) {
    pil::InputStream s(seed);
    const uint32_t span = static_cast<uint32_t>(hi - lo) + 1u;
    for (int i = 0; i < kMathCalls; ++i) {
        xs[i] = Q16::from_raw(lo + static_cast<int32_t>(s.next() % span));
        ys[i] = Q16::from_raw(lo + static_cast<int32_t>(s.next() % span));
        fxs[i] = xs[i].to_float();
        fys[i] = ys[i].to_float();
    }
}

void bench_math() {
    constexpr int32_t kOne = Q16::kOneRaw;
    constexpr int32_t kPi = 205887;  // pi in Q16
    fill_inputs(-kPi, kPi, 1);
    const uint32_t empty = time_unary(empty_unary);
    const uint32_t empty_f = time_unary_f(empty_unary_f);
    report_per_call("sin_instructions", time_unary([](Q16 x) { return mht::sin(x); }), empty);
    report_per_call("cos_instructions", time_unary([](Q16 x) { return mht::cos(x); }), empty);
    report_per_call("sinf_instructions", time_unary_f([](float x) { return std::sin(x); }), empty_f);

    fill_inputs(-4 * kOne, 4 * kOne, 2);
    const uint32_t empty2 = time_binary(empty_binary);
    const uint32_t empty2_f = time_binary_f(empty_binary_f);
    report_per_call("atan2_instructions",
                    time_binary([](Q16 y, Q16 x) { return mht::atan2(y, x); }), empty2);
    report_per_call("atan2f_instructions",
                    time_binary_f([](float y, float x) { return std::atan2(y, x); }), empty2_f);
    report_per_call("q16_mul_instructions", time_binary(q16_mul), empty2);
    report_per_call("q16_div_instructions", time_binary(q16_div), empty2);

    fill_inputs(0, 16 * kOne, 3);
    report_per_call("sqrt_instructions", time_unary([](Q16 x) { return mht::sqrt(x); }), empty);
    report_per_call("sqrtf_instructions", time_unary_f([](float x) { return std::sqrt(x); }), empty_f);
    report_per_call("reciprocal_instructions",
                    time_unary([](Q16 x) { return mht::reciprocal(x); }), empty);

    fill_inputs(-kOne, kOne, 4);
    report_per_call("acos_instructions", time_unary([](Q16 x) { return mht::acos(x); }), empty);
    report_per_call("acosf_instructions", time_unary_f([](float x) { return std::acos(x); }), empty_f);
}

// ---- control step over the recording ----
// The recording is read in chunks of kChunk ticks (file I/O outside the timed part); each
// chunk's loop (decode, convert to T, step) is timed as one interval, and the same loop with
// an empty step is subtracted, so the mean per tick is exact to 40/kChunk instructions.
// Each tick is also timed on its own for the maximum (resolution 40 instructions).
constexpr int kChunk = 500;

struct StepStats {
    uint64_t loop_counts = 0;
    uint32_t max_counts = 0;
    uint32_t ticks = 0;
    uint32_t follow_ticks = 0;
    uint32_t sp_at_call = 0;
};

const char* recording_path = nullptr;
uint32_t chunk[kChunk][pil::kInputWords];

template <class T>
__attribute__((noipa)) void empty_step(const StepInputs<T>&, StepOutputs<T>&) {}

template <class T, class Run>
bool replay(Run run, StepStats& stats) {
    const int file = open_file(recording_path, FileMode::ReadBinary);
    if (file < 0) return false;
    uint32_t header[pil::kHeaderWords];
    if (read_file(file, header, sizeof header) != sizeof header || header[0] != pil::kRecordMagic ||
        header[2] != static_cast<uint32_t>(pil::kInputWords)) {
        close_file(file);
        return false;
    }
    static StepInputs<Q16> q;
    static StepInputs<T> in;
    static StepOutputs<T> out;
    for (;;) {
        const size_t bytes = read_file(file, chunk, sizeof chunk);
        const int n = static_cast<int>(bytes / sizeof chunk[0]);
        if (n == 0) break;
        const uint32_t loop_start = systick_count();
        for (int t = 0; t < n; ++t) {
            pil::decode_inputs(chunk[t], q);
            if constexpr (std::is_same_v<T, Q16>) {
                in = q;
            } else {
                in = pil::convert_inputs<T>(q);
            }
            stats.sp_at_call = armv7m::stack_pointer();
            const uint32_t start = systick_count();
            run(in, out);
            const uint32_t c = counts_between(start, systick_count());
            if (c > stats.max_counts) stats.max_counts = c;
            if (out.status.mode == Mode::Follow) ++stats.follow_ticks;
        }
        stats.loop_counts += counts_between(loop_start, systick_count());
        stats.ticks += static_cast<uint32_t>(n);
    }
    close_file(file);
    return stats.ticks > 0;
}

template <class T>
StepStats empty_replay() {
    StepStats s;
    replay<T>([](const StepInputs<T>& i, StepOutputs<T>& o) { empty_step<T>(i, o); }, s);
    return s;
}

ControlStep<Q16> fixed_step(default_params<Q16>());
ControlStep<float> float_step(default_params<float>());
ControlStep<double> double_step(default_params<double>());

// ---- instructions per stage ----
// A second instantiation of the step whose probe reads SysTick at every stage boundary and
// adds the interval to that stage. The reads cost a few instructions each (measured below as
// probe_overhead_instructions: one begin + one end back to back); the headline step figures
// above come from the unprobed step.
struct SysTickStageProbe {
    static inline uint32_t last = 0;
    static inline uint64_t counts[kStageCount] = {};
    static void begin() { last = systick_count(); }
    static void end(StageId stage) {
        const uint32_t now = systick_count();
        counts[static_cast<int>(stage)] += counts_between(last, now);
        last = now;
    }
    static void clear() {
        for (uint64_t& c : counts) c = 0;
    }
};

ControlStep<Q16, SysTickStageProbe> fixed_probed(default_params<Q16>());
ControlStep<float, SysTickStageProbe> float_probed(default_params<float>());

constexpr const char* kStageNames[kStageCount] = {"inputs", "estimator", "follower",
                                                  "posture", "mixer", "pid"};

__attribute__((noinline)) uint32_t probe_overhead_counts() {
    SysTickStageProbe::clear();
    for (int i = 0; i < kMathCalls; ++i) {
        SysTickStageProbe::begin();
        SysTickStageProbe::end(StageId::Inputs);
    }
    const uint64_t c = SysTickStageProbe::counts[0];
    SysTickStageProbe::clear();
    return static_cast<uint32_t>(c);
}


// Keys are <prefix><type><suffix>: the first replay's prefix is empty (the figures
// tools/pil-bench has always read), the others' "<replay name>.".
const char* key_prefix = "";

const char* make_key(const char* name, const char* suffix) {
    static char key[96];
    char* p = key;
    for (const char* c = key_prefix; *c != '\0'; ++c) *p++ = *c;
    for (const char* c = name; *c != '\0'; ++c) *p++ = *c;
    for (const char* c = suffix; *c != '\0'; ++c) *p++ = *c;
    *p = '\0';
    return key;
}

void report_step(const char* name, const StepStats& s, const StepStats& empty) {
    const uint64_t step_counts = s.loop_counts > empty.loop_counts ? s.loop_counts - empty.loop_counts : 0u;
    report_tenths(make_key(name, "_step_instructions"),
                  step_counts * kInstructionsPerSysTickCount * 10u / s.ticks);
    report(make_key(name, "_step_instructions_max"), s.max_counts * kInstructionsPerSysTickCount);
    report(make_key(name, "_step_ticks"), s.ticks);
    report(make_key(name, "_step_follow_ticks"), s.follow_ticks);
}

void report_stages(const char* name, uint32_t ticks) {
    for (int k = 0; k < kStageCount; ++k) {
        char suffix[40];
        char* p = suffix;
        for (const char* c = "_stage_"; *c != '\0'; ++c) *p++ = *c;
        for (const char* c = kStageNames[k]; *c != '\0'; ++c) *p++ = *c;
        for (const char* c = "_instructions"; *c != '\0'; ++c) *p++ = *c;
        *p = '\0';
        report_tenths(make_key(name, suffix),
                      SysTickStageProbe::counts[k] * kInstructionsPerSysTickCount * 10u / ticks);
    }
    SysTickStageProbe::clear();
}

// Every replay starts from a freshly booted step, as the recording did.
template <class Step, class T>
void reboot(Step& step) {
    step = Step(default_params<T>());
}

// The Q16 and float steps (plain and probed) over the recording at recording_path.
bool replay_fixed_and_float() {
    reboot<ControlStep<Q16>, Q16>(fixed_step);
    reboot<ControlStep<float>, float>(float_step);
    reboot<ControlStep<Q16, SysTickStageProbe>, Q16>(fixed_probed);
    reboot<ControlStep<float, SysTickStageProbe>, float>(float_probed);
    StepStats fixed;
    if (!replay<Q16>([](const StepInputs<Q16>& i, StepOutputs<Q16>& o) { fixed_step.run(i, o); }, fixed)) {
        return false;
    }
    report_step("fixed", fixed, empty_replay<Q16>());
    StepStats single;
    replay<float>([](const StepInputs<float>& i, StepOutputs<float>& o) { float_step.run(i, o); },
                  single);
    report_step("float", single, empty_replay<float>());
    StepStats probed;
    SysTickStageProbe::clear();
    replay<Q16>([](const StepInputs<Q16>& i, StepOutputs<Q16>& o) { fixed_probed.run(i, o); }, probed);
    report_stages("fixed", probed.ticks);
    StepStats probed_f;
    replay<float>([](const StepInputs<float>& i, StepOutputs<float>& o) { float_probed.run(i, o); },
                  probed_f);
    report_stages("float", probed_f.ticks);
    return true;
}

}  // namespace

// pil_bench INPUTS.bin [NAME INPUTS.bin]...: the first recording gives the unprefixed figures
// (with the stack and the double step), each further one "NAME." figures of Q16 and float.
int main() {
    constexpr int kMaxArgs = 12;
    const char* argv[kMaxArgs];
    const int argc = command_line(argv, kMaxArgs);
    if (argc < 2 || argc % 2 != 0) {
        write_text("usage: pil_bench INPUTS.bin [NAME INPUTS.bin]...\n");
        return 2;
    }
    recording_path = argv[1];
    systick_start_free_running();
    report("instructions_per_systick_count", kInstructionsPerSysTickCount);

    bench_math();
    report_tenths("probe_overhead_instructions",
                  uint64_t{probe_overhead_counts()} * kInstructionsPerSysTickCount * 10u / kMathCalls);

    StepStats fixed;
    runtime::paint_stack();
    const bool ok_fixed = replay<Q16>(
        [](const StepInputs<Q16>& i, StepOutputs<Q16>& o) { fixed_step.run(i, o); }, fixed);
    const uint32_t high_water = runtime::stack_high_water_bytes();
    if (!ok_fixed) {
        write_text("pil_bench: cannot read the recording\n");
        return 1;
    }
    report("stack_bytes", high_water);
    const uint32_t above_call = reinterpret_cast<uint32_t>(_estack) - fixed.sp_at_call;
    report("step_stack_bytes", high_water > above_call ? high_water - above_call : 0u);

    StepStats dbl;
    replay<double>(
        [](const StepInputs<double>& i, StepOutputs<double>& o) { double_step.run(i, o); }, dbl);
    report_step("double", dbl, empty_replay<double>());

    if (!replay_fixed_and_float()) return 1;
    for (int a = 2; a + 1 < argc; a += 2) {
        char prefix[48];
        char* p = prefix;
        for (const char* c = argv[a]; *c != '\0' && p < prefix + sizeof prefix - 2; ++c) *p++ = *c;
        *p++ = '.';
        *p = '\0';
        key_prefix = prefix;
        recording_path = argv[a + 1];
        if (!replay_fixed_and_float()) {
            write_text("pil_bench: cannot read a recording\n");
            return 1;
        }
    }
    return 0;
}
