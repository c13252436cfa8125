// Purpose: job.json records round-trip; summary.csv and timings.csv have fixed columns and
// sorted rows whatever the order of the records; CSV quoting.
#include "batch/job_record.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace surecover::batch {
namespace {

JobRecord ok_record(const std::string& env, std::size_t index, double theta) {
  JobRecord r;
  r.environment = env;
  r.environment_index = index;
  r.theta_max_deg = theta;
  r.radius = 0.3;
  r.status = "ok";
  r.input_sha256 = std::string(64, 'a');
  r.coverage_ratio = 0.9771276969004835;
  r.ccr_area = 15.634043150407736;
  r.free_area = 16;
  r.envelope_ratio = 0.1 + 0.2;
  r.nodes = 224;
  r.edges = 13448;
  r.steps = 7799;
  r.plan_length = 21902.753535320888;
  r.lawnmower_ratio = 420.5;
  r.length_to_90 = 900.25;
  r.length_to_99 = 1800.5;
  r.graph = "adaptive";
  r.route = "tour";
  r.timings_s = {{"cspace", 1.9884e-05}, {"union", 0.447333505}, {"total", 0.6}, {"wall", 0.65}};
  return r;
}

JobRecord failed_record(const std::string& env, std::size_t index, double theta, const std::string& error) {
  JobRecord r;
  r.environment = env;
  r.environment_index = index;
  r.theta_max_deg = theta;
  r.radius = 0.3;
  r.status = "failed";
  r.error = error;
  r.timings_s = {{"wall", 0.001}};
  return r;
}

void expect_same(const JobRecord& a, const JobRecord& b) {
  EXPECT_EQ(a.environment, b.environment);
  EXPECT_EQ(a.environment_index, b.environment_index);
  EXPECT_EQ(a.theta_max_deg, b.theta_max_deg);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.error, b.error);
  EXPECT_EQ(a.input_sha256, b.input_sha256);
  EXPECT_EQ(a.coverage_ratio, b.coverage_ratio);
  EXPECT_EQ(a.ccr_area, b.ccr_area);
  EXPECT_EQ(a.free_area, b.free_area);
  EXPECT_EQ(a.envelope_ratio, b.envelope_ratio);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.plan_length, b.plan_length);
  EXPECT_EQ(a.timings_s, b.timings_s);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

const std::string kSummaryHeader =
    "environment,theta_max_deg,radius,status,coverage_ratio,ccr_area,free_area,envelope_ratio,nodes,edges,steps,"
    "plan_length,lawnmower_ratio,length_to_90,length_to_99,graph,route,error";

TEST(JobRecord, JsonRoundTripIsExact) {
  for (const JobRecord& r : {ok_record("square", 3, 2.25), failed_record("bad \"map\", x", 0, 0.5, "m.yaml:1:2: outer: no")}) {
    SCOPED_TRACE(r.environment);
    const nlohmann::ordered_json j = to_json(r);
    EXPECT_EQ(j["format"], kJobFormat);
    // Through text, as job.json is.
    const JobRecord back = record_from_json(nlohmann::json::parse(j.dump(1, ' ')));
    expect_same(r, back);
    EXPECT_EQ(to_json(back).dump(), j.dump());
  }
}

TEST(JobRecord, FromJsonRejectsWhatIsNotARecord) {
  EXPECT_THROW(record_from_json(nlohmann::json::array()), std::exception);
  EXPECT_THROW(record_from_json(nlohmann::json::parse(R"({"format": "surecover-plan/1"})")), std::exception);
  nlohmann::json j = to_json(ok_record("a", 0, 1));
  j.erase("nodes");
  EXPECT_THROW(record_from_json(j), std::exception);
  j = to_json(ok_record("a", 0, 1));
  j["theta_max_deg"] = "one";
  EXPECT_THROW(record_from_json(j), std::exception);
  j = to_json(ok_record("a", 0, 1));
  j["format"] = 1;
  EXPECT_THROW(record_from_json(j), std::exception);
}

TEST(SummaryCsv, HeaderHasExactlyTheDocumentedColumns) {
  EXPECT_EQ(summary_csv({}), kSummaryHeader + "\n");
  const std::vector<std::string> l = lines(summary_csv({ok_record("square", 0, 1)}));
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0], kSummaryHeader);
  EXPECT_EQ(l[1], "square,1,0.3,ok,0.9771276969004835,15.634043150407736,16,0.30000000000000004,224,13448,7799,"
                  "21902.753535320888,420.5,900.25,1800.5,adaptive,tour,");
}

TEST(SummaryCsv, FailedRowsHaveTheErrorAndNoNumbers) {
  const std::vector<std::string> l = lines(summary_csv({failed_record("bad", 1, 2.5, "bad.yaml: cannot read: gone")}));
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[1], "bad,2.5,0.3,failed,,,,,,,,,,,,,,bad.yaml: cannot read: gone");
  const std::vector<std::string> q = lines(summary_csv({failed_record("bad", 1, 2.5, "a.yaml:3:4: outer: x, y")}));
  EXPECT_EQ(q[1], "bad,2.5,0.3,failed,,,,,,,,,,,,,,\"a.yaml:3:4: outer: x, y\"");
}

TEST(SummaryCsv, RowsSortedByEnvironmentOrderThenThetaWhateverTheInputOrder) {
  // Environment order is the config's, not alphabetical.
  std::vector<JobRecord> records = {ok_record("zeta", 0, 0.5), ok_record("zeta", 0, 2),   ok_record("zeta", 0, 10),
                                    ok_record("alpha", 1, 1),  ok_record("alpha", 1, 1.5), ok_record("mid", 2, 3),
                                    failed_record("mid", 2, 4, "x")};
  const std::string expected = summary_csv(records);
  const std::vector<std::string> l = lines(expected);
  ASSERT_EQ(l.size(), 8u);
  const std::vector<std::string> keys = {"zeta,0.5,", "zeta,2,", "zeta,10,", "alpha,1,", "alpha,1.5,", "mid,3,", "mid,4,"};
  for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(l[i + 1].rfind(keys[i], 0), 0u) << l[i + 1];
  std::mt19937 rng(7);
  for (int round = 0; round < 20; ++round) {
    std::shuffle(records.begin(), records.end(), rng);
    EXPECT_EQ(summary_csv(records), expected);
    EXPECT_EQ(timings_csv(records), timings_csv({records.rbegin(), records.rend()}));
  }
}

TEST(TimingsCsv, OneColumnPerPhaseAndEmptyWhenUnknown) {
  const std::vector<std::string> l = lines(timings_csv({ok_record("square", 0, 1), failed_record("bad", 1, 1, "x")}));
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0], "environment,theta_max_deg,status,cspace_s,graph_s,start_s,all_pairs_s,forays_s,route_s,union_s,"
                  "envelope_s,total_s,wall_s");
  EXPECT_EQ(l[1], "square,1,ok,1.9884e-05,,,,,,0.447333505,,0.6,0.65");
  EXPECT_EQ(l[2], "bad,1,failed,,,,,,,,,,0.001");
}

TEST(CsvField, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(csv_field("plain text: ok"), "plain text: ok");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("\""), "\"\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\rhere"), "\"cr\rhere\"");
  EXPECT_EQ(csv_field("a,\"b\"\nc"), "\"a,\"\"b\"\"\nc\"");
}

TEST(ValidUtf8, KeepsUtf8AndReplacesEverythingElse) {
  const std::string fffd = "\xEF\xBF\xBD";
  EXPECT_EQ(valid_utf8("plain ascii"), "plain ascii");
  EXPECT_EQ(valid_utf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"), "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");
  EXPECT_EQ(valid_utf8("caf\xE9.yaml"), "caf" + fffd + ".yaml");      // Latin-1
  EXPECT_EQ(valid_utf8("\xC3"), fffd);                                  // truncated
  EXPECT_EQ(valid_utf8("\xC0\xAF"), fffd + fffd);                       // overlong '/'
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), fffd + fffd + fffd);            // surrogate
  EXPECT_EQ(valid_utf8("\xF4\x90\x80\x80"), fffd + fffd + fffd + fffd);  // above U+10FFFF
  EXPECT_EQ(valid_utf8("\xFF\xFE"), fffd + fffd);
  // The result is always something nlohmann can write.
  for (const std::string bad : {"\xE2\x82", "a\x80" "b", "\xF0\x9F\x98"})
    EXPECT_NO_THROW(nlohmann::json(valid_utf8(bad)).dump()) << bad;
}

TEST(SummaryCsv, EnvironmentNamesAreQuoted) {
  const std::vector<std::string> l = lines(summary_csv({ok_record("room, big", 0, 1)}));
  EXPECT_EQ(l[1].rfind("\"room, big\",1,0.3,ok,", 0), 0u) << l[1];
}

}  // namespace
}  // namespace surecover::batch
