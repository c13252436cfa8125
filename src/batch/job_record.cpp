// Purpose: job.json (de)serialisation and the CSV tables.
#include "batch/job_record.h"

#include "io/number_format.h"

#include <algorithm>
#include <stdexcept>

namespace surecover::batch {
namespace {

using io::format_double;

void sort_records(std::vector<JobRecord>& records) {
  std::sort(records.begin(), records.end(), [](const JobRecord& a, const JobRecord& b) {
    if (a.environment_index != b.environment_index) return a.environment_index < b.environment_index;
    return a.theta_max_deg < b.theta_max_deg;
  });
}

// Planner phases reported in timings.csv, in this order.
const std::vector<std::string>& phases() {
  static const std::vector<std::string> p = {"cspace", "graph", "start", "all_pairs", "forays", "route",
                                              "union", "envelope", "total", "wall"};
  return p;
}

}  // namespace

nlohmann::ordered_json to_json(const JobRecord& r) {
  nlohmann::ordered_json timings = nlohmann::ordered_json::object();
  for (const auto& [k, v] : r.timings_s) timings[k] = v;
  nlohmann::ordered_json out = {{"format", kJobFormat},
          {"environment", r.environment},
          {"environment_index", r.environment_index},
          {"theta_max_deg", r.theta_max_deg},
          {"radius", r.radius},
          {"status", r.status},
          {"error", r.error},
          {"input_sha256", r.input_sha256},
          {"coverage_ratio", r.coverage_ratio},
          {"ccr_area", r.ccr_area},
          {"free_area", r.free_area},
          {"envelope_ratio", r.envelope_ratio},
          {"nodes", r.nodes},
          {"edges", r.edges},
          {"steps", r.steps},
          {"plan_length", r.plan_length},
          {"lawnmower_ratio", r.lawnmower_ratio},
          {"length_to_90", r.length_to_90},
          {"length_to_99", r.length_to_99},
          {"graph", r.graph},
          {"route", r.route},
          {"timings_s", timings}};
  if (r.validation) {
    const JobValidation& v = *r.validation;
    out["validation"] = {{"trials", v.trials}, {"points", v.points}, {"seed", v.seed},
                         {"trials_run", v.trials_run}, {"steps_simulated", v.steps_simulated},
                         {"violations", v.violations}, {"worst_position_error", v.worst_position_error},
                         {"coverage_margin", v.coverage_margin}};
  }
  return out;
}

JobRecord record_from_json(const nlohmann::json& j) {
  if (!j.is_object() || j.value("format", "") != kJobFormat) throw std::runtime_error("not a " + std::string(kJobFormat) + " record");
  JobRecord r;
  r.environment = j.at("environment").get<std::string>();
  r.environment_index = j.at("environment_index").get<std::size_t>();
  r.theta_max_deg = j.at("theta_max_deg").get<double>();
  r.radius = j.at("radius").get<double>();
  r.status = j.at("status").get<std::string>();
  r.error = j.at("error").get<std::string>();
  r.input_sha256 = j.at("input_sha256").get<std::string>();
  r.coverage_ratio = j.at("coverage_ratio").get<double>();
  r.ccr_area = j.at("ccr_area").get<double>();
  r.free_area = j.at("free_area").get<double>();
  r.envelope_ratio = j.at("envelope_ratio").get<double>();
  r.nodes = j.at("nodes").get<std::size_t>();
  r.edges = j.at("edges").get<std::size_t>();
  r.steps = j.at("steps").get<std::size_t>();
  r.plan_length = j.at("plan_length").get<double>();
  // Fields of later versions: absent from records written before them.
  r.lawnmower_ratio = j.value("lawnmower_ratio", 0.0);
  r.length_to_90 = j.value("length_to_90", 0.0);
  r.length_to_99 = j.value("length_to_99", 0.0);
  r.graph = j.value("graph", std::string());
  r.route = j.value("route", std::string());
  for (const auto& [k, v] : j.at("timings_s").items()) r.timings_s[k] = v.get<double>();
  if (j.contains("validation")) {
    const auto& v = j.at("validation");
    JobValidation val;
    val.trials = v.at("trials").get<int>();
    val.points = v.at("points").get<int>();
    val.seed = v.at("seed").get<std::uint64_t>();
    val.trials_run = v.at("trials_run").get<int>();
    val.steps_simulated = v.at("steps_simulated").get<long>();
    val.violations = v.at("violations").get<int>();
    val.worst_position_error = v.at("worst_position_error").get<double>();
    val.coverage_margin = v.at("coverage_margin").get<double>();
    r.validation = val;
  }
  return r;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string valid_utf8(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const auto continuation = [&](std::size_t i) { return i < text.size() && (byte(i) & 0xC0) == 0x80; };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = byte(i);
    std::size_t n = 0;  // length of a well-formed sequence starting at i (0: none)
    if (c < 0x80) n = 1;
    else if (c >= 0xC2 && c <= 0xDF) n = continuation(i + 1) ? 2 : 0;
    else if (c >= 0xE0 && c <= 0xEF) {
      const unsigned char lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;  // no overlongs, no surrogates
      n = i + 1 < text.size() && byte(i + 1) >= lo && byte(i + 1) <= hi && continuation(i + 2) ? 3 : 0;
    } else if (c >= 0xF0 && c <= 0xF4) {
      const unsigned char lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;  // <= U+10FFFF
      n = i + 1 < text.size() && byte(i + 1) >= lo && byte(i + 1) <= hi && continuation(i + 2) && continuation(i + 3) ? 4 : 0;
    }
    if (n == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return out;
}

std::string summary_csv(std::vector<JobRecord> records) {
  sort_records(records);
  std::string out =
      "environment,theta_max_deg,radius,status,coverage_ratio,ccr_area,free_area,envelope_ratio,"
      "nodes,edges,steps,plan_length,lawnmower_ratio,length_to_90,length_to_99,graph,route,error";
  const bool validated = std::any_of(records.begin(), records.end(), [](const JobRecord& r) { return r.validation.has_value(); });
  out += validated ? ",validation_trials,validation_points,violations\n" : "\n";
  for (const JobRecord& r : records) {
    const bool ok = r.status == "ok";
    const auto num = [ok](double v) { return ok ? format_double(v) : std::string(); };
    const auto count = [ok](std::size_t v) { return ok ? std::to_string(v) : std::string(); };
    out += csv_field(r.environment) + "," + format_double(r.theta_max_deg) + "," +
           format_double(r.radius) + "," + r.status + "," + num(r.coverage_ratio) + "," +
           num(r.ccr_area) + "," + num(r.free_area) + "," + num(r.envelope_ratio) + "," +
           count(r.nodes) + "," + count(r.edges) + "," + count(r.steps) + "," +
           num(r.plan_length) + "," + num(r.lawnmower_ratio) + "," + num(r.length_to_90) + "," +
           num(r.length_to_99) + "," + csv_field(r.graph) + "," + csv_field(r.route) + "," + csv_field(r.error);
    if (validated) {
      if (r.validation) {
        out += ',';
        out += std::to_string(r.validation->trials_run);
        out += ',';
        out += std::to_string(r.validation->points);
        out += ',';
        out += std::to_string(r.validation->violations);
      } else {
        out += ",,,";
      }
    }
    out += "\n";
  }
  return out;
}

std::string timings_csv(std::vector<JobRecord> records) {
  sort_records(records);
  std::string out = "environment,theta_max_deg,status";
  for (const std::string& p : phases()) out += "," + p + "_s";
  out += "\n";
  for (const JobRecord& r : records) {
    out += csv_field(r.environment) + "," + format_double(r.theta_max_deg) + "," + r.status;
    for (const std::string& p : phases()) {
      const auto it = r.timings_s.find(p);
      out += ',';
      if (it != r.timings_s.end()) out += format_double(it->second);
    }
    out += "\n";
  }
  return out;
}

}  // namespace surecover::batch
