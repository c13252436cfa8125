// Purpose: shared helpers of the reports tests.
#include "reports/reports_test_support.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <libxml/HTMLparser.h>
#include <libxml/xpath.h>

#include <stdexcept>

namespace surecover::testing {

namespace fs = std::filesystem;

const fs::path& smoke_results() {
  // CTest runs every test in its own process: the first brings the directory up to date
  // under a lock (--resume replans only what changed), the others find it fresh.
  static const fs::path dir = [] {
    const fs::path out = SURECOVER_REPORTS_TEST_RESULTS;
    fs::create_directories(out.parent_path());
    const std::string lock_file = out.string() + ".lock";
    const int fd = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0 || ::flock(fd, LOCK_EX) != 0) throw std::runtime_error("cannot lock " + lock_file);
    // Up to date when its index.html (written last) is newer than the binary, the config
    // and the maps: then no batch runs at all (each test process would otherwise redraw
    // the figures).
    std::error_code ec;
    const auto written = fs::last_write_time(out / "index.html", ec);
    bool fresh = !ec && written > fs::last_write_time(SURECOVER_BINARY) &&
                 written > fs::last_write_time(repo_path("configs/smoke.yaml"));
    for (const auto& e : fs::recursive_directory_iterator(repo_path("maps/small")))
      fresh = fresh && e.last_write_time() < written;
    if (fresh) {
      ::close(fd);
      return out;
    }
    const TempDir scratch;
    const Outcome o = run_surecover(
        {"batch", repo_path("configs/smoke.yaml"), "--out", out.string(), "--resume", "--quiet", "--jobs", "2"},
        scratch.path());
    ::close(fd);
    if (o.exit_code != 0) throw std::runtime_error("surecover batch configs/smoke.yaml failed: " + o.err);
    return out;
  }();
  return dir;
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
