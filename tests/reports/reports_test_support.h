// Purpose: helpers of the reports tests: the shared smoke batch, running build/surecover,
// copying a result directory, and reading the HTML table cells with libxml2.
#pragma once

#include "batch/batch_test_support.h"

#include <filesystem>
#include <string>
#include <vector>

namespace surecover::testing {

// configs/smoke.yaml planned once into the build tree (under a lock, --resume), with its
// figures, index.html and ompl.log. Shared by the test processes; never modify it: copy it.
const std::filesystem::path& smoke_results();

// A copy of `from` at `to` (recursive).
void copy_tree(const std::filesystem::path& from, const std::filesystem::path& to);

// Cell texts of the rows of the <tbody> of the table with id `table_id` in an HTML page
// (parsed by libxml2's HTML parser); fails the test when there is no such table.
std::vector<std::vector<std::string>> html_table(const std::string& html, const std::string& table_id);

// Number of nodes an XPath expression selects in the page.
int html_count(const std::string& html, const std::string& xpath);

}  // namespace surecover::testing
