// Purpose: libFuzzer target for WKT: POLYGON and MULTIPOLYGON parsing, the writer's round
// trip, and a .wkt map read through io::read_map (parser, coordinate bound, validation of W).
// Anything but the documented errors (WktError, InputError) escaping is a finding, and so is
// a polygon that does not read back bit for bit from its own WKT.
#include "fuzz_support.h"
#include "io/input_error.h"
#include "io/map_reader.h"
#include "io/wkt.h"

#include <cstdlib>

namespace {

using namespace surecover;

bool same(const Ring& a, const Ring& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i].x() == b[i].x() && a[i].y() == b[i].y())) return false;
  return true;
}

bool same(const Polygon& a, const Polygon& b) {
  if (!same(a.outer, b.outer) || a.holes.size() != b.holes.size()) return false;
  for (std::size_t i = 0; i < a.holes.size(); ++i)
    if (!same(a.holes[i], b.holes[i])) return false;
  return true;
}

// Rings the writer keeps as they are: it closes every ring by repeating the first point, so a
// ring whose last point already equals its first reads back shorter; empty holes are dropped.
bool writable(const Polygon& p) {
  const auto plain = [](const Ring& r) { return r.size() < 2 || !(r.front() == r.back()); };
  if (p.outer.empty() || !plain(p.outer)) return false;
  for (const Ring& h : p.holes)
    if (h.empty() || !plain(h)) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string s = fuzz::text(data, size);
  try {
    const Polygon p = io::polygon_from_wkt(s);
    if (writable(p) && !same(io::polygon_from_wkt(io::to_wkt(p)), p)) std::abort();
  } catch (const io::WktError&) {
  }
  try {
    const MultiPolygon m = io::multipolygon_from_wkt(s);
    bool all = true;
    for (const Polygon& p : m) all = all && writable(p);
    if (all) {
      const MultiPolygon back = io::multipolygon_from_wkt(io::to_wkt(m));
      if (back.size() != m.size()) std::abort();
      for (std::size_t i = 0; i < m.size(); ++i)
        if (!same(back[i], m[i])) std::abort();
    }
  } catch (const io::WktError&) {
  }
  try {
    io::read_map(fuzz::scratch_file("map.wkt", data, size));
  } catch (const io::InputError&) {
  }
  return 0;
}
