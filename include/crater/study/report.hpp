// SPDX-License-Identifier: MIT
// report.json: schema_version, design summary, provenance, run counts, failures, then the kind's
// analysis (for oat: base_points[i].factors / .point / .outputs[metric].Q0 / .parameters[p]{...}).
// Built from verified records in design order only, so it does not depend on ranks or on resumes.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "crater/study/records.hpp"

namespace crater::study {

struct Design;
struct Plan;

inline constexpr int kReportSchemaVersion = 1;

nlohmann::json buildReport(const Design& design, const Plan& plan, const RunRecords& records,
                           const nlohmann::json& provenance);

// The tables printed at the end of a campaign (from the report alone).
std::string formatReport(const Design& design, const nlohmann::json& report);

struct DiffOptions {
  double rtol = 1e-6;
  double atol = 0;
};

// Compares every value of `reference` with `report`: pass when |ours - ref| <= atol + rtol |ref|.
// Prints each comparison and a summary. Returns 0 (all pass), 1 (some fail), 2 (unreadable input,
// or values of the reference missing from the report).
int diffReports(const std::filesystem::path& report, const std::filesystem::path& reference,
                const DiffOptions& options, std::ostream& out);

}  // namespace crater::study
