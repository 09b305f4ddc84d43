// SPDX-License-Identifier: MIT
// The `oat` part of report.json (per base point: Q0, then per parameter QL, QH, slopes, SI, EI, PC)
// and its text form, laid out like the paper's Tables 1-3 (values) and 5-6 (EI, PC).
#include <map>
#include <sstream>

#include "crater/study/oat.hpp"
#include "crater/study/plan.hpp"
#include "crater/study/table.hpp"

namespace crater::study {
using nlohmann::json;

namespace {

json optionalNumber(const std::optional<double>& value) { return value ? json(*value) : json(nullptr); }

json indexJson(const LocalIndex& index) {
  json reasons = json::object();
  for (const auto& [field, why] : index.reasons) reasons[field] = why;
  return {{"P0", index.P0},
          {"PL", index.PL},
          {"PH", index.PH},
          {"QL", optionalNumber(index.QL)},
          {"QH", optionalNumber(index.QH)},
          {"slope_low", optionalNumber(index.slope_low)},
          {"slope_high", optionalNumber(index.slope_high)},
          {"SI", optionalNumber(index.SI)},
          {"EI", optionalNumber(index.EI)},
          {"PC", optionalNumber(index.PC)},
          {"nonlinearity", optionalNumber(index.nonlinearity)},
          {"flags", index.flags},
          {"reasons", reasons}};
}

// The runs of one base point, by role and parameter.
struct PointRuns {
  const PlannedRun* base = nullptr;
  std::map<std::string, const PlannedRun*> low, high;
};

}  // namespace

json OatMethod::analyse(const Design& design, const Plan& plan, const RunRecords& records) const {
  std::vector<PointRuns> point_runs(plan.base_points.size());
  for (const PlannedRun& run : plan.runs) {
    PointRuns& runs = point_runs[run.base_point];
    if (run.role == "base") runs.base = &run;
    if (run.role == "low") runs.low[run.parameter] = &run;
    if (run.role == "high") runs.high[run.parameter] = &run;
  }
  std::vector<std::string> names;
  for (const OatParameter& parameter : parameters) names.push_back(parameter.name);

  json base_points = json::array();
  for (std::size_t b = 0; b < plan.base_points.size(); ++b) {
    const PointRuns& runs = point_runs[b];
    json point_json = {{"index", b}, {"factors", plan.base_points[b].factors}, {"point", runs.base->parameters}};
    json run_names = {{"base", runs.base->hash}};
    for (const OatParameter& parameter : parameters)
      run_names[parameter.name] = {{"low", runs.low.at(parameter.name)->hash}, {"high", runs.high.at(parameter.name)->hash}};
    point_json["runs"] = run_names;

    json outputs = json::object();
    for (const OutputSpec& output : design.outputs) {
      const Observation q0 = observe(records, runs.base->hash, output.metric);
      std::vector<LocalIndex> indices;
      std::vector<double> variances;
      for (const OatParameter& parameter : parameters) {
        const PlannedRun& low = *runs.low.at(parameter.name);
        const PlannedRun& high = *runs.high.at(parameter.name);
        const double p0 = runs.base->parameters[parameter.name].get<double>();
        const double pl = low.parameters[parameter.name].get<double>();
        const double ph = high.parameters[parameter.name].get<double>();
        indices.push_back(localIndex(q0, observe(records, low.hash, output.metric),
                                     observe(records, high.hash, output.metric), p0, pl, ph));
        variances.push_back(inputVariance(pl, ph, variance.range_sigmas));
      }
      percentageContributions(indices, variances, names);
      json output_json = {{"label", output.label}, {"Q0", optionalNumber(q0.value)}};
      if (!q0.value) output_json["reasons"] = {{"Q0", q0.missing_reason}};
      json parameter_json = json::object();
      for (std::size_t i = 0; i < parameters.size(); ++i) {
        json entry = indexJson(indices[i]);
        entry["variance"] = variances[i];
        parameter_json[parameters[i].name] = std::move(entry);
      }
      output_json["parameters"] = std::move(parameter_json);
      outputs[output.metric] = std::move(output_json);
    }
    point_json["outputs"] = std::move(outputs);
    base_points.push_back(std::move(point_json));
  }
  return {{"base_points", base_points}};
}

namespace {

std::string levelText(const json& level) { return level.is_string() ? level.get<std::string>() : level.dump(); }

std::string cell(const json& value, int digits, const json& flags) {
  if (!value.is_number()) return "-";
  std::string text = fixed(value.get<double>(), digits);
  if (flags.is_array())
    for (const json& flag : flags)
      if (flag == "degraded") text += "*";
  return text;
}

}  // namespace

std::string OatMethod::formatTables(const json& report) const {
  std::ostringstream out;
  const json& points = report.at("base_points");
  const json& outputs = report.at("design").at("outputs");
  if (points.empty()) return "";
  std::vector<std::string> factor_names;
  for (const auto& [name, level] : points[0].at("factors").items()) factor_names.push_back(name);
  // nlohmann sorts keys; use the design's factor order instead.
  if (report.at("design").contains("factors")) {
    factor_names.clear();
    for (const json& factor : report["design"]["factors"]) factor_names.push_back(factor.at("name").get<std::string>());
  }

  // Tables 1-3: the outputs at every base point.
  TextTable values("Outputs at the base points (Q0; the paper's Tables 1-3)");
  std::vector<std::string> header = factor_names;
  for (const json& output : outputs) header.push_back(output.at("metric").get<std::string>());
  if (header.empty() || factor_names.empty()) header.insert(header.begin(), "point");
  values.header(header);
  for (const json& point : points) {
    std::vector<std::string> row;
    if (factor_names.empty()) row.push_back(std::to_string(point.at("index").get<int>()));
    for (const std::string& name : factor_names) row.push_back(levelText(point["factors"][name]));
    for (const json& output : outputs) row.push_back(cell(point["outputs"][output["metric"].get<std::string>()]["Q0"], 3, json()));
    values.row(row);
  }
  out << values.str() << "\n";

  // Tables 5-6: one table per combination of all factors but the last, columns = the last factor.
  const std::string column_factor = factor_names.empty() ? "" : factor_names.back();
  std::vector<std::string> group_keys;
  std::map<std::string, std::vector<const json*>> groups;
  std::map<std::string, std::string> group_titles;
  for (const json& point : points) {
    json group = point["factors"];
    if (!column_factor.empty()) group.erase(column_factor);
    const std::string key = group.dump();
    if (!groups.count(key)) {
      group_keys.push_back(key);
      std::string title;
      for (const std::string& name : factor_names)
        if (name != column_factor) title += (title.empty() ? "" : ", ") + name + " = " + levelText(group[name]);
      group_titles[key] = title;
    }
    groups[key].push_back(&point);
  }
  for (const auto& [index_name, digits, caption] :
       {std::tuple{"EI", 6, "Elasticity index EI (the paper's Table 5)"},
        std::tuple{"PC", 2, "Percentage contribution PC, per cent (the paper's Table 6)"}}) {
    for (const std::string& key : group_keys) {
      const std::string title = std::string(caption) + (group_titles[key].empty() ? "" : ": " + group_titles[key]);
      TextTable table(title);
      std::vector<std::string> columns = {column_factor.empty() ? "index" : index_name + std::string(" \\ ") + column_factor};
      for (const json* point : groups[key])
        columns.push_back(column_factor.empty() ? "base" : levelText((*point)["factors"][column_factor]));
      table.header(columns);
      for (const json& output : outputs) {
        const std::string metric = output["metric"].get<std::string>();
        for (const OatParameter& parameter : parameters) {
          std::vector<std::string> row = {std::string(index_name) + " " + parameter.label + "," + output["label"].get<std::string>()};
          for (const json* point : groups[key]) {
            const json& entry = (*point)["outputs"][metric]["parameters"][parameter.name];
            row.push_back(cell(entry[index_name], digits, entry["flags"]));
          }
          table.row(row);
        }
      }
      out << table.str() << "\n";
    }
  }
  out << "(* = degraded: one-sided slope; - = not computable, see report.json reasons)\n";
  return out.str();
}

}  // namespace crater::study
