#include "firmware/params/param_store.hpp"

#include "firmware/params/param_codec.hpp"

namespace mht::storage {

namespace {

// What each bank decoded to, filled by the bank store's PayloadCheck.
struct Decoded {
    Params<Q16>* sets[2]{};  // where each bank decodes to (save: one scratch for both)
    ParamStatus status[2]{};
};

bool accept_params(void* context, int bank, uint16_t version, const uint8_t* payload,
                   uint32_t available, uint32_t length) {
    Decoded& d = *static_cast<Decoded*>(context);
    d.status[bank] = decode_params(version, payload, available, length, *d.sets[bank]);
    return d.status[bank].ok();
}

BankPair read_param_banks(const FlashDevice& flash, const ParamStoreLayout& layout, Decoded& d) {
    uint8_t buffer[kParamReadBytes];
    return read_banks(flash, layout, kParamMagic, kParamFormatPositional, kParamFormatVersion,
                      buffer, kParamReadBytes, PayloadCheck{&d, accept_params});
}

}  // namespace

ParamLoadReport load_params(const FlashDevice& flash, const ParamStoreLayout& layout,
                            Params<Q16>& out) {
    ParamLoadReport report;
    Params<Q16> decoded[2] = {default_params<Q16>(), default_params<Q16>()};
    Decoded d{{&decoded[0], &decoded[1]}, {}};
    const BankPair pair = read_param_banks(flash, layout, d);
    for (int b = 0; b < 2; ++b) {
        const BankRead& r = pair.banks[b];
        report.banks[b] = BankState{r.record, d.status[b], r.sequence, r.version};
    }
    const int chosen = pair.newest;
    report.blank = report.banks[0].record == RecordStatus::Blank &&
                   report.banks[1].record == RecordStatus::Blank;
    if (chosen < 0) {
        out = default_params<Q16>();
        report.fault = fault_code(FaultFamily::ParameterStore);
        return report;
    }
    const BankState& other = report.banks[1 - chosen];
    const bool newer_rejected = other.record == RecordStatus::Valid && !other.params.ok() &&
                                sequence_newer(other.sequence, report.banks[chosen].sequence);
    report.outcome = newer_rejected ? ParamLoadOutcome::Older : ParamLoadOutcome::Newest;
    report.bank = chosen;
    report.sequence = report.banks[chosen].sequence;
    out = decoded[chosen];
    return report;
}

ParamSaveReport save_params(const FlashDevice& flash, const ParamStoreLayout& layout,
                            const Params<Q16>& params) {
    ParamSaveReport report;
    report.params = validate_params(params);
    if (!report.params.ok()) return report;

    Params<Q16> scratch = default_params<Q16>();
    Decoded d{{&scratch, &scratch}, {}};
    const BankPair pair = read_param_banks(flash, layout, d);
    uint8_t payload[kParamPayloadBytes];
    encode_params(params, payload);
    const BankWrite w = write_next_bank(flash, layout, pair, kParamMagic, kParamFormatVersion,
                                        payload, static_cast<uint16_t>(kParamPayloadBytes));
    report.flash = w.flash;
    report.bank = w.bank;
    report.sequence = w.sequence;
    return report;
}

}  // namespace mht::storage
