// Purpose: the coverage-against-plan-length chart (reports/coverage_curve_svg.h): valid
// SVG (libxml2) with one curve point per input point inside the plot, the marker and line
// the viewer moves, and the axes' mapping in data attributes.
#include "reports/coverage_curve_svg.h"

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>

#include <sstream>

namespace surecover::reports {
namespace {

struct Svg {
  explicit Svg(const std::string& text) : doc(xmlReadMemory(text.data(), static_cast<int>(text.size()), "chart.svg", "UTF-8", XML_PARSE_NONET)) {}
  ~Svg() { xmlFreeDoc(doc); }
  std::string attribute(const std::string& xpath, const char* name) const {
    xmlXPathContextPtr ctx = xmlXPathNewContext(doc);
    xmlXPathRegisterNs(ctx, BAD_CAST "s", BAD_CAST "http://www.w3.org/2000/svg");
    xmlXPathObjectPtr found = xmlXPathEvalExpression(BAD_CAST xpath.c_str(), ctx);
    std::string value;
    if (found && found->nodesetval && found->nodesetval->nodeNr > 0) {
      xmlChar* v = xmlGetProp(found->nodesetval->nodeTab[0], BAD_CAST name);
      if (v) value = reinterpret_cast<const char*>(v);
      xmlFree(v);
    }
    xmlXPathFreeObject(found);
    xmlXPathFreeContext(ctx);
    return value;
  }
  xmlDocPtr doc;
};

TEST(CoverageCurveSvg, CurveMarkerAndAxesMapping) {
  const std::vector<std::pair<double, double>> curve = {{0, 0}, {100, 0.3}, {250, 0.62}, {400, 0.9}, {1000, 0.95}};
  const Svg svg(coverage_curve_svg(curve, 1000.0, 420, 260));
  ASSERT_NE(svg.doc, nullptr) << "not well-formed XML";
  std::istringstream points(svg.attribute("//s:polyline", "points"));
  std::vector<std::pair<double, double>> xy;
  for (std::string pair; points >> pair;) {
    const std::size_t comma = pair.find(',');
    xy.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
  }
  ASSERT_EQ(xy.size(), curve.size());
  const double left = std::stod(svg.attribute("/s:svg", "data-left")), right = std::stod(svg.attribute("/s:svg", "data-right"));
  const double top = std::stod(svg.attribute("/s:svg", "data-top")), bottom = std::stod(svg.attribute("/s:svg", "data-bottom"));
  EXPECT_EQ(std::stod(svg.attribute("/s:svg", "data-x-max")), 1000.0);
  for (std::size_t i = 0; i < xy.size(); ++i) {
    EXPECT_NEAR(xy[i].first, left + (right - left) * curve[i].first / 1000.0, 0.06) << i;
    EXPECT_NEAR(xy[i].second, bottom - (bottom - top) * curve[i].second, 0.06) << i;
  }
  EXPECT_FALSE(svg.attribute("//s:circle[@id='chart-marker']", "cx").empty());
  EXPECT_FALSE(svg.attribute("//s:line[@id='chart-now']", "x1").empty());
}

}  // namespace
}  // namespace surecover::reports
