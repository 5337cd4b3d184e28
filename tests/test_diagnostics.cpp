// Diagnostics as files, in the manner of Slang's tests/diagnostics: each
// case's input, tests/diagnostics/NAME.glint (or NAME/main.glint for a case
// that needs imports), sits beside INPUT.expected, the exact text the front
// end reports for it: every diagnostic as format_diagnostic writes it, in
// order. See tests/diagnostics/README.md.
//
//   test_diagnostics            compare against the .expected files
//   test_diagnostics --update   rewrite them (review every changed file!)
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "glint/base/diagnostics.hpp"
#include "glint/compiler/sema.hpp"
#include "support/test_support.hpp"

using namespace glint;
namespace fs = std::filesystem;

namespace {

bool g_update = false;

constexpr const char* kExpected = ".expected";
constexpr const char* kEntry = "main.glint";  // the entry file of an import case folder
// Stands for the absolute path of tests/diagnostics in the output, so that
// the expected files do not depend on where the tree lies.
constexpr const char* kDirToken = "<tests/diagnostics>";

fs::path diag_dir() { return glint::test::source_dir() / "tests" / "diagnostics"; }

struct Case {
  std::string name;   // test name: the file's stem, or the folder's name
  std::string input;  // relative to tests/diagnostics, '/'-separated
};

// Every NAME.glint directly in tests/diagnostics, and NAME/main.glint for
// every folder NAME; sorted by input.
std::vector<Case> find_cases() {
  std::vector<Case> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(diag_dir(), ec)) {
    const std::string file = e.path().filename().string();
    if (e.is_directory())
      out.push_back({file, file + "/" + kEntry});
    else if (e.is_regular_file() && e.path().extension() == ".glint")
      out.push_back({e.path().stem().string(), file});
  }
  std::sort(out.begin(), out.end(), [](const Case& a, const Case& b) { return a.input < b.input; });
  return out;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

// What the front end reports for one case: loaded from tests/diagnostics as
// the working directory, so file names come out as the paths relative to it
// (the loader keeps an input's name as given, and names an import by the
// importing file's name joined with the import's path). Imports may not
// leave the folder of the input.
std::string produce(const std::string& input) {
  const fs::path dir = fs::canonical(diag_dir());
  struct InDirectory {
    fs::path before = fs::current_path();
    explicit InDirectory(const fs::path& d) { fs::current_path(d); }
    ~InDirectory() { fs::current_path(before); }
  };
  AnalyzedSources a;
  {
    InDirectory here(dir);
    LoadOptions options;
    const fs::path folder = fs::path(input).parent_path();
    options.root = folder.empty() ? fs::path(".") : folder;
    a = load_and_analyze({input}, options);
  }
  std::string out;
  for (const Diagnostic& d : a.diagnostics) out += format_diagnostic(d, &a.sources.texts);
  replace_all(out, dir.string(), kDirToken);
  return out;
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < s.size()) {
    size_t nl = s.find('\n', start);
    if (nl == std::string::npos) nl = s.size();
    lines.push_back(s.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

// A line with every byte outside printable ASCII written as \xNN, so that a
// difference in tabs, trailing spaces or encoding is visible.
std::string escaped(const std::string& line) {
  std::string out = "\"";
  for (unsigned char c : line) {
    if (c == '\\' || c == '"')
      out += fmt::format("\\{}", char(c));
    else if (c >= 0x20 && c < 0x7f)
      out.push_back(char(c));
    else
      out += fmt::format("\\x{:02x}", c);
  }
  return out + "\"";
}

// A readable account of how `actual` differs from `expected`: the first
// differing line of each, then a line diff (longest common subsequence)
// with two lines of context, at most 60 lines of it.
std::string describe_difference(const std::string& expected, const std::string& actual) {
  const auto e = split_lines(expected), a = split_lines(actual);
  size_t first = 0;
  while (first < e.size() && first < a.size() && e[first] == a[first]) ++first;
  std::string out;
  if (first == e.size() && first == a.size()) {
    // Same lines: only the final newline differs.
    return fmt::format("the lines are the same; the expected text {} with a newline, the actual text {}\n",
                       expected.ends_with('\n') ? "ends" : "does not end",
                       actual.ends_with('\n') ? "does" : "does not");
  }
  out += fmt::format("first difference at line {}:\n  expected: {}\n  actual:   {}\n", first + 1,
                     first < e.size() ? escaped(e[first]) : "(end of file)",
                     first < a.size() ? escaped(a[first]) : "(end of file)");
  // LCS table over the lines; the outputs are small.
  const size_t n = e.size(), m = a.size();
  std::vector<std::vector<uint32_t>> lcs(n + 1, std::vector<uint32_t>(m + 1, 0));
  for (size_t i = n; i-- > 0;)
    for (size_t j = m; j-- > 0;)
      lcs[i][j] = e[i] == a[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  struct Row {
    char op;  // ' ', '-', '+'
    size_t line;  // 1-based, in the expected file for ' ' and '-', in the actual output for '+'
    std::string text;
  };
  std::vector<Row> rows;
  size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && e[i] == a[j]) {
      rows.push_back({' ', i + 1, e[i]});
      ++i, ++j;
    } else if (i < n && (j == m || lcs[i + 1][j] >= lcs[i][j + 1])) {
      rows.push_back({'-', i + 1, e[i]});
      ++i;
    } else {
      rows.push_back({'+', j + 1, a[j]});
      ++j;
    }
  }
  out += "diff (- expected, + actual):\n";
  size_t shown = 0;
  bool gap = false;
  for (size_t r = 0; r < rows.size(); ++r) {
    bool near = false;
    for (size_t k = r > 2 ? r - 2 : 0; k < std::min(rows.size(), r + 3) && !near; ++k) near = rows[k].op != ' ';
    if (!near) {
      gap = true;
      continue;
    }
    if (gap && shown > 0) out += "  ...\n";
    gap = false;
    if (++shown > 60) {
      out += "  ... (more differences)\n";
      break;
    }
    out += fmt::format("{}{:4}| {}\n", rows[r].op, rows[r].line, rows[r].text);
  }
  return out;
}

class DiagnosticCase : public ::testing::Test {
 public:
  explicit DiagnosticCase(Case c) : case_(std::move(c)) {}
  void TestBody() override {
    const fs::path input = diag_dir() / case_.input;
    ASSERT_TRUE(fs::is_regular_file(input)) << input << ": an import case folder needs an entry file " << kEntry;
    const std::string actual = produce(case_.input);
    const fs::path expected_path = diag_dir() / (case_.input + kExpected);
    if (g_update) {
      std::ofstream(expected_path, std::ios::binary) << actual;
      return;
    }
    ASSERT_TRUE(fs::exists(expected_path)) << expected_path << " missing: run test_diagnostics --update and review it";
    const std::string expected = glint::test::read_text(expected_path);
    if (actual != expected) {
      ADD_FAILURE() << "tests/diagnostics/" << case_.input << ": the front end's output differs from "
                    << case_.input << kExpected << "\n"
                    << describe_difference(expected, actual)
                    << "(run test_diagnostics --update if the change is intended, and review the diff)";
    }
  }

 private:
  Case case_;
};

}  // namespace

// The suite itself: cases exist, none shares a name, every input has its
// expected file and every expected file its input.
TEST(DiagnosticFiles, EveryCaseHasAnExpectedFileAndEveryExpectedFileACase) {
  const auto cases = find_cases();
  ASSERT_FALSE(cases.empty()) << "no cases in " << diag_dir();
  std::set<std::string> names, inputs;
  for (const Case& c : cases) {
    EXPECT_TRUE(names.insert(c.name).second) << "two cases named '" << c.name << "' (a file and a folder?)";
    inputs.insert(c.input);
    const bool exists = fs::is_regular_file(diag_dir() / c.input);
    EXPECT_TRUE(exists) << "tests/diagnostics/" << c.input << " missing: an import case folder's entry file is "
                        << kEntry;
    if (exists && !g_update) {
      EXPECT_TRUE(fs::exists(diag_dir() / (c.input + kExpected)))
          << "tests/diagnostics/" << c.input << " has no " << c.input << kExpected
          << ": run test_diagnostics --update and review it";
    }
  }
  for (const auto& e : fs::recursive_directory_iterator(diag_dir())) {
    const std::string rel = fs::relative(e.path(), diag_dir()).generic_string();
    if (!e.is_regular_file() || !rel.ends_with(kExpected)) continue;
    const std::string input = rel.substr(0, rel.size() - std::string(kExpected).size());
    EXPECT_TRUE(inputs.count(input))
        << "tests/diagnostics/" << rel << " has no input: " << input
        << " is not a case (a NAME.glint in tests/diagnostics, or NAME/" << kEntry << "); delete it or add the input";
  }
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--update") g_update = true;
  for (const Case& c : find_cases())
    ::testing::RegisterTest("Diagnostics", c.name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                            [c]() -> DiagnosticCase* { return new DiagnosticCase(c); });
  return RUN_ALL_TESTS();
}
