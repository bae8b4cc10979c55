#include "firmware/params/param_codec.hpp"

#include <cstddef>

namespace mht::storage {

namespace {

uint32_t get_u32(const uint8_t* p) {
    return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}

Q16 get_q16(const uint8_t* p) { return Q16::from_raw(static_cast<int32_t>(get_u32(p))); }

ParamStatus malformed() { return ParamStatus{ParamError::OutOfRange, -1}; }

// Format 1: field i at bytes 4i..4i+3; fields past the record keep their defaults.
ParamStatus decode_positional(const uint8_t* payload, uint32_t available, uint32_t length,
                              Params<Q16>& candidate) {
    if (length % kParamPositionalFieldBytes != 0u || length == 0u) return malformed();
    const uint32_t stored = available / kParamPositionalFieldBytes;
    for (uint32_t id = 0; id < stored; ++id) {
        const ParamField<Q16>* f = param_by_id<Q16>(static_cast<int>(id));
        if (f != nullptr) f->ref(candidate) = get_q16(payload + size_t{id} * kParamPositionalFieldBytes);
    }
    return ParamStatus{};
}

// Format 2: (id, value) entries with increasing ids.
ParamStatus decode_keyed(const uint8_t* payload, uint32_t available, uint32_t length,
                         Params<Q16>& candidate) {
    if (length % kParamEntryBytes != 0u || length == 0u) return malformed();
    int previous = -1;
    for (uint32_t off = 0; off + kParamEntryBytes <= available; off += kParamEntryBytes) {
        const int id = payload[off] | (payload[off + 1] << 8);
        if (id <= previous) return malformed();
        previous = id;
        const ParamField<Q16>* f = param_by_id<Q16>(id);
        if (f != nullptr) f->ref(candidate) = get_q16(payload + off + 2);
    }
    return ParamStatus{};
}

}  // namespace

void encode_params(const Params<Q16>& params, uint8_t* out) {
    for (const ParamField<Q16>& f : kParamFields<Q16>) {  // in id order
        const uint32_t raw = static_cast<uint32_t>(f.get(params).raw());
        const uint16_t id = static_cast<uint16_t>(f.id);
        out[0] = static_cast<uint8_t>(id);
        out[1] = static_cast<uint8_t>(id >> 8);
        out[2] = static_cast<uint8_t>(raw);
        out[3] = static_cast<uint8_t>(raw >> 8);
        out[4] = static_cast<uint8_t>(raw >> 16);
        out[5] = static_cast<uint8_t>(raw >> 24);
        out += kParamEntryBytes;
    }
}

ParamStatus decode_params(uint16_t version, const uint8_t* payload, uint32_t available,
                          uint32_t length, Params<Q16>& out) {
    Params<Q16> candidate = default_params<Q16>();
    ParamStatus s = malformed();
    if (version == kParamFormatPositional) s = decode_positional(payload, available, length, candidate);
    if (version == kParamFormatVersion) s = decode_keyed(payload, available, length, candidate);
    if (!s.ok()) return s;
    return assign_params(out, candidate);
}

}  // namespace mht::storage
