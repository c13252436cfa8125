// Purpose: located one-line errors for the YAML readers.
#include "io/yaml_errors.h"

#include "io/input_error.h"

#include <yaml-cpp/eventhandler.h>

#include <sstream>

namespace surecover::io {
namespace {

// Counts documents, keeping where the latest one's first node starts.
class DocumentCounter : public YAML::EventHandler {
 public:
  int documents = 0;
  YAML::Mark first_node;  // of the latest document

  void OnDocumentStart(const YAML::Mark&) override {
    ++documents;
    seen_node_ = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (!seen_node_) first_node = mark;
    seen_node_ = true;
  }
  bool seen_node_ = false;
};

}  // namespace

std::optional<YAML::Node> load_one_document(const std::string& text, const std::string& origin) {
  // Stops at the second document: the endless stream of empty documents that yaml-cpp 0.7
  // produces for some malformed text counts as one.
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCounter counter;
  while (counter.documents < 2 && parser.HandleNextDocument(counter)) {
  }
  if (counter.documents == 0) return std::nullopt;
  if (counter.documents > 1)
    throw InputError(located_message(origin, line_of(counter.first_node), column_of(counter.first_node), "",
                                     "expected one YAML document, found a second one (or text that is not YAML)"));
  return YAML::Load(text);
}

void fail_at(const std::string& origin, const YAML::Node& node, const std::string& field,
             const std::string& message) {
  const YAML::Mark mark = node.Mark();
  throw InputError(located_message(origin, line_of(mark), column_of(mark), field, message));
}

}  // namespace surecover::io
