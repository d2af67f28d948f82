// rejectDuplicateKeys(): a pass over the YAML event stream, because yaml-cpp's node tree keeps
// the first of two equal keys and no longer says that there were two.

#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "pemo/core/error.hpp"
#include "yaml_view.hpp"

namespace pemo::tasks {
namespace {

class DuplicateKeyFinder final : public YAML::EventHandler {
 public:
  explicit DuplicateKeyFinder(std::string file) : file_(std::move(file)) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { leaf(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { leaf(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    leaf(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    open(false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    open(true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool map = false;
    bool atKey = true;  // a mapping's next node is a key
    std::string path;
    std::string key;  // of the value being read
    std::size_t index = 0;
    std::unordered_map<std::string, YAML::Mark> marks;  // key -> where it first appeared
  };

  std::string childPath(const Frame& f) const {
    if (!f.map) return f.path + "[" + std::to_string(f.index) + "]";
    return f.path.empty() ? f.key : f.path + "." + f.key;
  }

  // A scalar, null or alias; `value` null for the last two.
  void leaf(const YAML::Mark& mark, const std::string* value) {
    if (frames_.empty()) return;
    Frame& f = frames_.back();
    if (f.map && f.atKey) {
      f.key = value ? *value : "";
      f.atKey = false;
      if (!value || *value == "<<") return;  // null keys and merge keys are not names
      const auto [first, inserted] = f.marks.emplace(*value, mark);
      if (!inserted) {
        const YAML::Mark& before = first->second;
        std::ostringstream s;
        s << file_ << ":" << mark.line + 1 << ": " << childPath(f)
          << ": duplicate key (first at line " << before.line + 1;
        if (before.line == mark.line)
          s << ", column " << before.column + 1 << "; again at column " << mark.column + 1;
        s << "); give each key once";
        throw InputError(s.str());
      }
      return;
    }
    valueDone(f);
  }

  void valueDone(Frame& f) {
    if (f.map)
      f.atKey = true;
    else
      ++f.index;
  }

  void open(bool map) {
    Frame child;
    child.map = map;
    if (!frames_.empty()) {
      Frame& parent = frames_.back();
      // A collection used as a key has no name to report; its own keys are checked all the same.
      child.path = parent.map && parent.atKey ? parent.path + ".?" : childPath(parent);
    }
    frames_.push_back(std::move(child));
  }

  void close() {
    frames_.pop_back();
    if (frames_.empty()) return;
    Frame& parent = frames_.back();
    if (parent.map && parent.atKey)
      parent.atKey = false;  // it was a key
    else
      valueDone(parent);
  }

  std::string file_;
  std::vector<Frame> frames_;
};

}  // namespace

void rejectDuplicateKeys(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DuplicateKeyFinder finder(file);
  while (parser.HandleNextDocument(finder)) {
  }
}

}  // namespace pemo::tasks
