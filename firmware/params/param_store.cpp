#include "firmware/params/param_store.hpp"

#include "firmware/params/param_codec.hpp"
#include "firmware/storage/record_log.hpp"

namespace mht::storage {

static_assert(record_bytes(kParamPayloadBytes) <= kParamSlotBytes,
              "a format-2 record must fit its slot: raise kParamSlotBytes (a format change)");
static_assert(kParamSlotBytes % kPhraseBytes == 0 && kParamSlotsPerSector >= 2);

namespace {

RecordLogLayout param_log(const ParamStoreLayout& l) {
    return RecordLogLayout{{l.sector[0], l.sector[1]}, kParamSlotBytes, kParamMagic,
                           kParamFormatPositional, kParamFormatVersion};
}

// A committed, CRC-correct record the scan found; decoded only afterwards, newest first, so
// the boot decodes one record in the usual case and no Params copy lives in the scan.
struct Candidate {
    int sector = 0;
    uint32_t slot = 0;
    uint32_t sequence = 0;
};

struct Survey {
    static constexpr uint32_t kMax = 2 * kParamSlotsPerSector;  // every slot of the log
    Candidate found[kMax];
    uint32_t count = 0;
    uint32_t bad_crc = 0;
    uint32_t torn = 0;
    bool read_error = false;
};

void survey_slot(void* context, int sector, uint32_t slot, RecordStatus status,
                 const RecordHeader& header) {
    Survey& s = *static_cast<Survey*>(context);
    if (status == RecordStatus::Valid) {
        // Insert keeping newest first (wrap-safe).
        uint32_t i = s.count < Survey::kMax ? s.count++ : Survey::kMax - 1;
        while (i > 0 && sequence_newer(header.sequence, s.found[i - 1].sequence)) {
            s.found[i] = s.found[i - 1];
            --i;
        }
        s.found[i] = Candidate{sector, slot, header.sequence};
    } else if (status == RecordStatus::BadCrc) {
        ++s.bad_crc;
    } else if (status == RecordStatus::ReadError) {
        s.read_error = true;
    } else {
        ++s.torn;
    }
}

// Scans the log and decodes its records newest first into `out` (written only by the record
// accepted, param_codec.hpp) until one passes; `buffer` holds kParamReadBytes.
RecordLogScan find_in_force(const FlashDevice& flash, const RecordLogLayout& log, uint8_t* buffer,
                            Params<Q16>& out, Survey& s, ParamLoadReport& r) {
    const RecordLogScan scan = scan_record_log(flash, log, RecordLogVisitor{&s, survey_slot});
    r.records = s.count;
    r.bad_crc = s.bad_crc;
    r.torn = s.torn;
    r.read_error = s.read_error || scan.read_error;
    r.blank = scan.used[0] == 0 && scan.used[1] == 0;
    for (uint32_t i = 0; i < s.count; ++i) {
        const Candidate& c = s.found[i];
        RecordHeader h{};
        if (read_record_at(flash, log_slot_address(log, c.sector, c.slot), kParamMagic,
                           kParamFormatPositional, kParamFormatVersion, h, buffer,
                           kParamReadBytes) != RecordStatus::Valid) {
            r.read_error = true;  // the cells changed since the scan
            continue;
        }
        const uint32_t available = h.length < kParamReadBytes ? h.length : kParamReadBytes;
        const ParamStatus verdict = decode_params(h.version, buffer, available, h.length, out);
        if (verdict.ok()) {
            r.sector = c.sector;
            r.slot = c.slot;
            r.sequence = c.sequence;
            r.version = h.version;
            return scan;
        }
        if (r.rejected++ == 0) r.rejection = verdict;
    }
    return scan;
}

}  // namespace

ParamLoadReport load_params(const FlashDevice& flash, const ParamStoreLayout& layout,
                            Params<Q16>& out) {
    const RecordLogLayout log = param_log(layout);
    ParamLoadReport report;
    Survey s;
    uint8_t buffer[kParamReadBytes];
    find_in_force(flash, log, buffer, out, s, report);
    if (report.sector < 0) {
        out = kDefaultParams<Q16>;  // the constant itself: no temporary copy on the boot stack
        report.fault = fault_code(FaultFamily::ParameterStore);
        return report;
    }
    // Every record decoded before the one in force was newer and rejected.
    report.outcome = report.rejected > 0 ? ParamLoadOutcome::Older : ParamLoadOutcome::Newest;
    return report;
}

ParamSaveReport save_params(const FlashDevice& flash, const ParamStoreLayout& layout,
                            const Params<Q16>& params) {
    ParamSaveReport report;
    report.params = validate_params(params);
    if (!report.params.ok()) return report;

    const RecordLogLayout log = param_log(layout);
    ParamLoadReport found;
    Survey s;
    {
        // One buffer: the records read back while looking for the set in force, then the new one.
        static_assert(kParamPayloadBytes <= kParamReadBytes);
        uint8_t buffer[kParamReadBytes];
        Params<Q16> scratch = default_params<Q16>();
        const RecordLogScan scan = find_in_force(flash, log, buffer, scratch, s, found);
        if (found.read_error) {
            // Which sector holds the set in force is unknown: erase nothing.
            report.flash = FlashResult::DeviceError;
            return report;
        }
        encode_params(params, buffer);
        RecordHeader header;
        header.magic = kParamMagic;
        // Past every committed record, a rejected one too, so the new one is unambiguously newest.
        header.sequence = (s.count > 0 ? s.found[0].sequence : 0u) + 1u;
        header.version = kParamFormatVersion;
        header.length = static_cast<uint16_t>(kParamPayloadBytes);
        // Home: the set in force's sector, never erased by this save.
        const RecordLogAppend a = append_to_record_log(flash, log, scan, found.sector, header, buffer);
        report.flash = a.flash;
        report.sector = a.sector;
        report.slot = a.slot;
        report.sequence = header.sequence;
        report.erased = a.erased;
    }
    return report;
}

}  // namespace mht::storage
