#pragma once
/// \file
/// A run's record as JSON text and back, bit for bit: the message a worker rank sends to rank 0
/// under `mpirun` (app/campaign/mpi_runner.hpp), and readable when debugging one.
///
///   {"run": 7, "grid_point": 1, "draw": 3, "seed": …, "status": "ok", "message": "",
///    "parameters": "<RunPlan::parameters>", "dimensions": [[key, label, value], …],
///    "controllers": [{"controller": "pd", "status": "ok", "message": "", "seconds": 0.02,
///                     "metrics": [[metric, joint, value], …]}, …]}
///
/// Doubles are written as nlohmann writes them, the shortest text that reads back as the same
/// double (-0.0 and subnormals included); NaN as null, read back as a quiet NaN (what the
/// database keeps of any NaN: SQLite stores it as NULL); +inf and -inf as the strings "inf" and
/// "-inf". A string that is not valid UTF-8 (JSON cannot hold it) is written as {"hex": "…"} of
/// its bytes, so a message is never altered.

#include <string>

#include "app/campaign/records.hpp"

namespace robosmc::app {

/// The record as one line of JSON.
std::string record_to_json(const RunRecord& record);

/// The record `text` holds; throws RecordsError naming what is malformed.
RunRecord record_from_json(const std::string& text);

}  // namespace robosmc::app
