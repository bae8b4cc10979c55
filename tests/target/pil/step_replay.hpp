// Open-loop replay of a recorded run through ControlStep<Q16>: one recorded input record per
// tick in, one output record per tick out. The QEMU program and its host twin are this same
// function with different file I/O, so their output files must be identical word for word.
#pragma once

#include <cstdint>

#include "firmware/app/control_step.hpp"
#include "firmware/params/params.hpp"
#include "tests/target/pil/digest.hpp"
#include "tests/target/pil/step_words.hpp"

namespace mht::pil {

struct ReplayResult {
    bool ok = false;
    const char* error = "";
    uint32_t ticks = 0;
    Digest outputs;  // every output word of every tick
};

// read(words, n) -> bool fills n words; write(words, n) -> bool. Call once per program: the
// step object lives in static storage, as on the board (it is about 1 KiB), and starts from
// its power-on state.
template <class Read, class Write>
ReplayResult replay_recording(Read read, Write write) {
    static ControlStep<Q16> step(default_params<Q16>());
    ReplayResult r;
    uint32_t header[kHeaderWords];
    if (!read(header, kHeaderWords) || header[0] != kRecordMagic ||
        header[1] != kRecordVersion || header[2] != static_cast<uint32_t>(kInputWords)) {
        r.error = "not an input recording of this format (magic, version, words per tick)";
        return r;
    }
    const uint32_t out_header[kHeaderWords] = {kRecordMagic, kRecordVersion,
                                               static_cast<uint32_t>(kOutputWords), 0};
    if (!write(out_header, kHeaderWords)) {
        r.error = "cannot write the output file";
        return r;
    }
    uint32_t in_words[kInputWords];
    uint32_t out_words[kOutputWords];
    StepInputs<Q16> in;
    StepOutputs<Q16> out;
    while (read(in_words, kInputWords)) {
        decode_inputs(in_words, in);
        step.run(in, out);
        encode_outputs(out, out_words);
        for (uint32_t w : out_words) r.outputs.add(w);
        if (!write(out_words, kOutputWords)) {
            r.error = "cannot write the output file";
            return r;
        }
        ++r.ticks;
    }
    r.ok = r.ticks > 0;
    if (!r.ok) r.error = "the recording holds no ticks";
    return r;
}

}  // namespace mht::pil
