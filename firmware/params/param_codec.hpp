// Params<Q16> as the payload of a parameter record.
//
// Format 2 (written): one entry per parameter, in increasing id order, 6 bytes each, little-
//   endian: u16 id, i32 raw Q16 value. Values are keyed by id, so a record stays readable
//   whatever order or group the table lists parameters in: ids this firmware does not know (a
//   newer firmware's, or retired) are skipped; parameters the record lacks keep their defaults.
// Format 1 (read only, the layout before ids were keys): the raw Q16 of every field, i32 little-
//   endian, at position = id. Its ids are format 2's, so a board saved by an older firmware
//   boots with its saved set.
// Either way the result is validated as a whole.
#pragma once

#include <cstdint>

#include "firmware/params/param_validation.hpp"
#include "firmware/params/params.hpp"

namespace mht::storage {

inline constexpr uint16_t kParamFormatPositional = 1;
inline constexpr uint16_t kParamFormatVersion = 2;
inline constexpr uint32_t kParamEntryBytes = 6;          // format 2
inline constexpr uint32_t kParamPositionalFieldBytes = 4;  // format 1
inline constexpr uint32_t kParamPayloadBytes =
    static_cast<uint32_t>(kParamFieldCount<Q16>) * kParamEntryBytes;
// Bytes a reader needs: ids increase, so every entry with an id below kParamNextId lies in the
// first kParamNextId entries (and format 1 is shorter).
inline constexpr uint32_t kParamReadBytes = static_cast<uint32_t>(kParamNextId) * kParamEntryBytes;

// Writes kParamPayloadBytes bytes (format 2).
void encode_params(const Params<Q16>& params, uint8_t* out);

// Decodes a record of `version` over the defaults and validates the result: `payload` holds
// the first `available` of its `length` bytes. `out` is written only when the status is ok. A
// length that is not a whole number of entries, or ids that do not increase, are OutOfRange
// with field -1.
ParamStatus decode_params(uint16_t version, const uint8_t* payload, uint32_t available,
                          uint32_t length, Params<Q16>& out);

}  // namespace mht::storage
