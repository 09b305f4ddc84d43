// SPDX-License-Identifier: MIT
// Verified run records by run hash: what the analysis reads (never the run folders directly).
#pragma once
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>

namespace crater::study {

struct RunRecords {
  std::map<std::string, nlohmann::json> by_hash;  // complete, checksum-verified run.json records

  const nlohmann::json* find(const std::string& hash) const {
    const auto it = by_hash.find(hash);
    return it == by_hash.end() ? nullptr : &it->second;
  }
};

// One output value of one run, or why there is none.
struct Observation {
  std::optional<double> value;
  std::string missing_reason;
};

// The finite number `metric` of the run `hash`, or why there is none (no record, failed, missing).
Observation observe(const RunRecords& records, const std::string& hash, const std::string& metric);

}  // namespace crater::study
