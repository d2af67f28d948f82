// Every relative link of README.md and docs/*.md names a file or folder of the repository.
// Links to other sites are not followed (no network in tests); anchors are not checked.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Link {
  int line = 0;
  std::string target;
};

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

std::string withoutCodeSpans(const std::string& line) {
  static const std::regex span("`[^`]*`");
  return std::regex_replace(line, span, "");
}

// The targets of inline links and images, `[text](target)` or `[text](target "title")`, outside
// fenced and indented code blocks and code spans.
std::vector<Link> linksIn(const std::string& markdown) {
  static const std::regex link(R"(\]\(\s*<?([^)\s>]+)>?(\s+"[^"]*")?\s*\))");
  std::vector<Link> links;
  std::istringstream in(markdown);
  std::string line;
  bool fenced = false, indentedCode = false, previousBlank = true;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::size_t first = line.find_first_not_of(" \t");
    const bool blank = first == std::string::npos;
    if (!blank &&
        (startsWith(line.substr(first), "```") || startsWith(line.substr(first), "~~~"))) {
      fenced = !fenced;
      previousBlank = false;
      continue;
    }
    const bool indented = startsWith(line, "    ") || startsWith(line, "\t");
    indentedCode = !fenced && indented && (previousBlank || indentedCode);
    if (!blank) previousBlank = false;
    if (blank) {
      previousBlank = true;
      continue;
    }
    if (fenced || indentedCode) continue;
    const std::string text = withoutCodeSpans(line);
    for (std::sregex_iterator m(text.begin(), text.end(), link), end; m != end; ++m)
      links.push_back({number, (*m)[1].str()});
  }
  return links;
}

bool isExternal(const std::string& target) {
  static const std::regex scheme("^[A-Za-z][A-Za-z0-9+.-]*:");
  return std::regex_search(target, scheme);
}

// "file:line: target (why)" for every relative link of `file` that does not resolve inside `root`.
std::vector<std::string> brokenLinks(const fs::path& file, const fs::path& root) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const fs::path top = fs::weakly_canonical(root);
  std::vector<std::string> broken;
  for (const Link& l : linksIn(text.str())) {
    if (isExternal(l.target) || startsWith(l.target, "#")) continue;
    const std::string path = l.target.substr(0, l.target.find_first_of("#?"));
    const fs::path resolved = fs::weakly_canonical(file.parent_path() / path);
    const auto rel = resolved.lexically_relative(top);
    std::string why;
    if (rel.empty() || startsWith(rel.string(), "..")) {
      why = "outside the repository";
    } else if (!fs::exists(resolved)) {
      why = "no such file";
    } else {
      continue;
    }
    broken.push_back(file.string() + ":" + std::to_string(l.line) + ": " + l.target + " (" + why +
                     ")");
  }
  return broken;
}

std::vector<fs::path> documentation(const fs::path& root) {
  std::vector<fs::path> files{root / "README.md"};
  for (const auto& e : fs::directory_iterator(root / "docs"))
    if (e.path().extension() == ".md") files.push_back(e.path());
  return files;
}

TEST(DocLinks, FindsLinksOutsideCodeOnly) {
  const std::string md =
      "See [design](docs/design.md) and ![fig](img/a.svg \"Figure\").\n"
      "A span `[x](not/a/link.md)` and [web](https://example.org).\n"
      "\n"
      "    [indented](code/block.md)\n"
      "\n"
      "```\n"
      "[fenced](code/fence.md)\n"
      "```\n"
      "Last [one](../x.md#part).\n";
  const std::vector<Link> links = linksIn(md);
  ASSERT_EQ(links.size(), 4u);
  EXPECT_EQ(links[0].target, "docs/design.md");
  EXPECT_EQ(links[1].target, "img/a.svg");
  EXPECT_EQ(links[2].target, "https://example.org");
  EXPECT_EQ(links[3].target, "../x.md#part");
  EXPECT_EQ(links[3].line, 9);
}

// The check itself must fail on a broken link: a scratch tree with one good and two bad ones.
TEST(DocLinks, ReportsMissingTargetsAndTargetsOutsideTheTree) {
  const fs::path root =
      fs::temp_directory_path() /
      ("pemo_doc_links_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(root);
  fs::create_directories(root / "docs");
  std::ofstream(root / "docs" / "here.md") << "x\n";
  std::ofstream(root / "docs" / "page.md")
      << "[good](here.md#a) [gone](missing.md) [out](../../elsewhere/README.md)\n";
  const auto broken = brokenLinks(root / "docs" / "page.md", root);
  fs::remove_all(root);
  ASSERT_EQ(broken.size(), 2u);
  EXPECT_NE(broken[0].find("missing.md (no such file)"), std::string::npos) << broken[0];
  EXPECT_NE(broken[1].find("(outside the repository)"), std::string::npos) << broken[1];
}

TEST(DocLinks, EveryRelativeLinkOfTheDocumentationResolves) {
  const fs::path root(PEMO_SOURCE_DIR);
  const auto files = documentation(root);
  ASSERT_GT(files.size(), 5u);
  for (const fs::path& file : files) {
    for (const std::string& b : brokenLinks(file, root)) ADD_FAILURE() << b;
  }
}

}  // namespace
