// Purpose: shared helpers of the reports tests.
#include "reports/reports_test_support.h"

#include "support/shared_results.h"

#include <libxml/HTMLparser.h>
#include <png.h>
#include <libxml/xpath.h>

#include <cstdlib>
#include <stdexcept>

namespace surecover::testing {

namespace fs = std::filesystem;

const fs::path& smoke_results() {
  // In the build tree, shared by the test processes: the first to find it stale replans it
  // (--resume replans only what changed) and redraws its report, the others read it as it is
  // (tests/support/shared_results.h).
  static const fs::path dir = [] {
    const fs::path out = SURECOVER_REPORTS_TEST_RESULTS;
    refresh_shared_results(out, {SURECOVER_BINARY, repo_path("configs/smoke.yaml"), repo_path("maps/small")}, [&] {
      const TempDir scratch;
      const Outcome o = run_surecover(
          {"batch", repo_path("configs/smoke.yaml"), "--out", out.string(), "--resume", "--quiet", "--jobs", "2"},
          scratch.path());
      if (o.exit_code != 0) throw std::runtime_error("surecover batch configs/smoke.yaml failed: " + o.err);
    });
    return out;
  }();
  return dir;
}

Image read_png_rgba(const fs::path& file) {
  Image img;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, file.c_str())) return img;
  image.format = PNG_FORMAT_RGBA;
  img.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, img.rgba.data(), 0, nullptr)) return {};
  img.width = static_cast<int>(image.width);
  img.height = static_cast<int>(image.height);
  return img;
}

int run_chromium(const TempDir& scratch, const std::string& args, const fs::path& log) {
  const std::string command = "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-background-networking "
                              "--no-first-run --user-data-dir='" + (scratch / "profile").string() +
                              "' --enable-logging=stderr --v=0 " + args + " 2> '" + log.string() + "'";
  return std::system(command.c_str());
}

std::vector<std::string> console_messages(const std::string& log) {
  std::vector<std::string> messages;
  for (std::size_t at = log.find("CONSOLE"); at != std::string::npos; at = log.find("CONSOLE", at + 1)) {
    const std::size_t begin = log.rfind('\n', at), end = log.find('\n', at);
    messages.push_back(log.substr(begin == std::string::npos ? 0 : begin + 1,
                                  end == std::string::npos ? std::string::npos : end - begin - 1));
  }
  return messages;
}

void copy_tree(const fs::path& from, const fs::path& to) {
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

namespace {

struct Doc {
  explicit Doc(const std::string& html)
      : doc(htmlReadMemory(html.data(), static_cast<int>(html.size()), "index.html", "UTF-8",
                           HTML_PARSE_NOERROR | HTML_PARSE_NOWARNING | HTML_PARSE_NONET)) {}
  ~Doc() { xmlFreeDoc(doc); }
  htmlDocPtr doc;
};

std::string text_of(xmlNodePtr node) {
  xmlChar* t = xmlNodeGetContent(node);
  std::string s = t ? reinterpret_cast<const char*>(t) : "";
  xmlFree(t);
  return s;
}

}  // namespace

std::vector<std::vector<std::string>> html_table(const std::string& html, const std::string& table_id) {
  std::vector<std::vector<std::string>> rows;
  const Doc d(html);
  if (d.doc == nullptr) {
    ADD_FAILURE() << "libxml2 cannot parse the page";
    return rows;
  }
  xmlXPathContextPtr ctx = xmlXPathNewContext(d.doc);
  const std::string path = "//table[@id='" + table_id + "']/tbody/tr";
  xmlXPathObjectPtr found = xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(path.c_str()), ctx);
  if (found == nullptr || found->nodesetval == nullptr || found->nodesetval->nodeNr == 0) {
    ADD_FAILURE() << "no rows of table " << table_id;
  } else {
    for (int i = 0; i < found->nodesetval->nodeNr; ++i) {
      std::vector<std::string> cells;
      for (xmlNodePtr c = found->nodesetval->nodeTab[i]->children; c != nullptr; c = c->next)
        if (c->type == XML_ELEMENT_NODE && xmlStrcmp(c->name, reinterpret_cast<const xmlChar*>("td")) == 0)
          cells.push_back(text_of(c));
      rows.push_back(std::move(cells));
    }
  }
  xmlXPathFreeObject(found);
  xmlXPathFreeContext(ctx);
  return rows;
}

int html_count(const std::string& html, const std::string& xpath) {
  const Doc d(html);
  if (d.doc == nullptr) return -1;
  xmlXPathContextPtr ctx = xmlXPathNewContext(d.doc);
  xmlXPathObjectPtr found = xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(xpath.c_str()), ctx);
  const int n = found && found->nodesetval ? found->nodesetval->nodeNr : 0;
  xmlXPathFreeObject(found);
  xmlXPathFreeContext(ctx);
  return n;
}

}  // namespace surecover::testing
