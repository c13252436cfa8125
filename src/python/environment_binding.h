// Purpose: surecover.Environment (a map W as planned, with where it came from) and
// surecover.read_map().
#pragma once

#include "io/map_reader.h"

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

namespace surecover::python {

// What a Python Environment holds; never changed once made (Python sees read-only
// properties), shared with the plans made from it.
struct EnvironmentData {
  io::MapFile map;                   // name, W, the file's start
  std::string origin;                // names the map in error messages: the path as given, or the name
  std::string format;                // "YAML map", "WKT", ... or "arrays" (built in Python)
  std::vector<std::string> sources;  // every file read
};

using EnvironmentHandle = std::shared_ptr<EnvironmentData>;

void bind_environment(pybind11::module_& m);

}  // namespace surecover::python
