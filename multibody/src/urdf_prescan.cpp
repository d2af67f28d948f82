#include "urdf_prescan.hpp"

#include <algorithm>
#include <cstring>

#include "pemo/core/error.hpp"
#include "pemo/multibody/urdf.hpp"

namespace pemo::multibody::detail {
namespace {

// Walks the text once, counting lines, without building anything.
class Scanner {
 public:
  explicit Scanner(const std::string& text) : text_(text) {}

  bool done() const { return pos_ >= text_.size(); }
  int line() const { return line_; }
  bool startsWith(const char* prefix) const {
    return text_.compare(pos_, std::strlen(prefix), prefix) == 0;
  }
  // Whether an element named `name` opens here: "<name" followed by a space, '>' or '/'.
  bool startsWithTag(const char* name) const {
    const std::size_t end = pos_ + 1 + std::strlen(name);
    return text_.compare(pos_ + 1, std::strlen(name), name) == 0 && end < text_.size() &&
           std::strchr(" \t\r\n/>", text_[end]) != nullptr;
  }
  char peek() const { return text_[pos_]; }
  void advance(std::size_t count = 1) {
    const std::size_t end = std::min(text_.size(), pos_ + count);
    line_ += static_cast<int>(std::count(text_.begin() + static_cast<std::ptrdiff_t>(pos_),
                                         text_.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
    pos_ = end;
  }
  // Moves onto the next `c`, or to the end of the text.
  void skipTo(char c) {
    const std::size_t found = text_.find(c, pos_);
    advance(found == std::string::npos ? text_.size() - pos_ : found - pos_);
  }
  // Moves past the next `terminator`, or to the end of the text.
  void skipPast(const char* terminator) {
    const std::size_t found = text_.find(terminator, pos_);
    advance(found == std::string::npos ? text_.size() - pos_
                                       : found - pos_ + std::strlen(terminator));
  }
  // Moves past the '>' that ends a tag, ignoring '>' inside quoted attribute values; returns
  // whether the tag closed itself ("/>").
  bool skipTag() {
    char quote = '\0';
    char previous = '\0';
    while (!done()) {
      const char c = peek();
      advance();
      if (quote != '\0') {
        if (c == quote) quote = '\0';
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        return previous == '/';
      }
      previous = c;
    }
    return false;
  }

 private:
  const std::string& text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

void prescanUrdf(const std::string& xml, const std::string& source) {
  Scanner scan(xml);
  int depth = 0;
  int links = 0;
  while (!scan.done()) {
    if (scan.peek() != '<') {
      scan.skipTo('<');
    } else if (scan.startsWith("<!--")) {
      scan.skipPast("-->");
    } else if (scan.startsWith("<![CDATA[")) {
      scan.skipPast("]]>");
    } else if (scan.startsWith("<?")) {
      scan.skipPast("?>");
    } else if (scan.startsWith("<!") || scan.startsWith("</")) {
      const bool closing = scan.startsWith("</");
      scan.skipPast(">");
      if (closing) depth = std::max(0, depth - 1);
    } else {
      const int line = scan.line();
      const std::string where = source + ": line " + std::to_string(line) + ": ";
      // Depth 1 is the top element (<robot>), so its links open at depth 2.
      if (depth == 1 && scan.startsWithTag("link") && ++links > kMaxUrdfLinks)
        throw ModelError(where + "more than the cap of " + std::to_string(kMaxUrdfLinks) +
                         " <link> elements in a robot description");
      if (!scan.skipTag() && ++depth > kMaxUrdfNesting)
        throw ModelError(where + "XML elements nest deeper than " +
                         std::to_string(kMaxUrdfNesting) +
                         " levels (a URDF needs fewer than 10); refused before parsing");
    }
  }
}

}  // namespace pemo::multibody::detail
