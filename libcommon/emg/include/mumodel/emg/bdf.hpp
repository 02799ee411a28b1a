// SPDX-License-Identifier: GPL-3.0-or-later
// The EMG as BDF+ (24-bit EDF+, written through EDFlib) so that EMG software opens it: one signal
// per channel in uV, the discharge times as annotations (docs/emg-model.md "BDF+").
#pragma once
#include <string>

#include "mumodel/emg/electrodes.hpp"
#include "mumodel/emg/simulate.hpp"

namespace mumodel::emg {

inline constexpr int kBdfDigitalMax = 8388607;  // 2^23 - 1; the minimum is its negative, so 0 V is 0

// How the samples are cut into BDF+ data records: whole samples in a record whose duration is a
// whole number of 10 us (EDF+), records as long as possible up to 1 s while the annotation signals
// (at most 64, one annotation per signal and record) hold every discharge.
struct BdfLayout {
  int samples_per_record = 0;
  int record_duration = 0;  // [10 us]
  long long records = 0;
  int annotation_signals = 1;
};

// InputError ("--bdf: ...") when fs has no such record or the discharges do not fit.
BdfLayout bdf_layout(double fs, long long n_samples, long long n_annotations, int n_channels);

// The physical maximum of a channel whose largest |sample| is `peak_uv` [uV]: rounded up to whole
// uV, at least 1 (EDFlib writes the header's 8-character field by truncating the decimal digits of
// the double, so only whole numbers come back exactly; 24 bits leave ample resolution).
double bdf_physical_max(double peak_uv);

// Writes e's signals and discharge times (annotations "MU <unit>", onsets from the first sample,
// rounded to 0.1 ms) to path, atomically. The last record is padded with zeros.
void write_bdf(const std::string& path, const Emg& e, const Montage& m);

}  // namespace mumodel::emg
