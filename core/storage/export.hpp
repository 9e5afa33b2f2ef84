#pragma once
// Export of one recorded session for other tools.
//
// CSV: a header "tick,t [s],<name> [<unit>],..." (one column per signal, flags last), then one row per
// recorded frame; numbers with 17 significant digits, so they read back exactly.
//
// MAT: a MATLAB level-5 MAT-file (MathWorks, "MAT-File Format", level 5), written by hand, uncompressed,
// little-endian: a 128-byte header, then one miMATRIX element per variable: column vectors (N x 1
// double) "tick", "t" [s] and one per signal named after it (made a valid MATLAB name), the scalar
// "sample_rate_hz", the char rows "units" ("name [unit]" per signal, comma separated) and "event_text"
// (one "tick kind payload" line per event), and "event_tick" (M x 1). load('x.mat') in MATLAB or
// scipy.io.loadmat reads it.

#include "core/storage/session_reader.hpp"

#include <ostream>
#include <string>

namespace posicast::storage {

void exportCsv(const SessionReader& session, std::ostream& out);
// To a file, all or nothing (AtomicFile): a failure or a kill leaves the previous file as it was.
// Throw std::runtime_error naming the file when it cannot be written, DamagedChunk on a damaged chunk.
void exportCsv(const SessionReader& session, const std::string& path);
void exportMat(const SessionReader& session, const std::string& path);

// A valid MATLAB variable name for a signal name: letters, digits and '_', starting with a letter, at
// most 63 characters ("acc desired" -> "acc_desired", "2nd" -> "s_2nd").
std::string matlabName(const std::string& name);

} // namespace posicast::storage
