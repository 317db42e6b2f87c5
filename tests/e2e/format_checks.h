#pragma once
// Checks of the formats `grader check` writes for tools, shared by the end-to-end tests: a JUnit XML
// well-formedness and structure check (no XML library: a small checker of the XML 1.0 the grader writes),
// validation against the Jenkins xUnit plugin's junit-10.xsd with xmllint (tests/e2e/junit-10.xsd),
// Gradescope's results.json keys and types, GitHub's workflow-command grammar.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace grader::e2e {

// ---------------------------------------------------------------------------------------------------------
// A small XML 1.0 well-formedness checker: the prolog, elements that nest and close, attributes quoted and
// not repeated, references that are predefined entities or character references of XML characters, no '<'
// or raw '&' in text, no characters XML forbids, one root element. Enough for what the grader writes (no
// DTD, no CDATA, no processing instructions beyond the declaration, no comments).

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;  ///< values with references resolved
  std::vector<XmlElement> children;
  std::string text;  ///< character data directly inside, references resolved
};

class XmlChecker {
 public:
  explicit XmlChecker(const std::string& text) : text_(text) {}

  /// The root element, or nullopt with error() saying what is wrong and where.
  std::optional<XmlElement> parse() {
    if (!checkCharacters()) return std::nullopt;
    if (text_.rfind("<?xml", 0) == 0) {
      const std::size_t end = text_.find("?>");
      if (end == std::string::npos) return failAt(0, "unterminated XML declaration");
      at_ = end + 2;
    }
    skipSpace();
    XmlElement root;
    if (!element(root)) return std::nullopt;
    skipSpace();
    if (at_ != text_.size()) return failAt(at_, "content after the root element");
    return root;
  }
  const std::string& error() const { return error_; }

 private:
  std::nullopt_t failAt(std::size_t where, const std::string& what) {
    if (error_.empty()) error_ = what + " at byte " + std::to_string(where);
    return std::nullopt;
  }
  bool fail(const std::string& what) {
    failAt(at_, what);
    return false;
  }

  /// Every character is one XML 1.0 allows, in valid UTF-8.
  bool checkCharacters() {
    for (std::size_t i = 0; i < text_.size();) {
      const auto c = static_cast<unsigned char>(text_[i]);
      std::size_t length = c < 0x80           ? 1
                           : (c >> 5) == 0x6  ? 2
                           : (c >> 4) == 0xE  ? 3
                           : (c >> 3) == 0x1E ? 4
                                              : 0;
      if (length == 0 || i + length > text_.size()) return failAt(i, "malformed UTF-8"), false;
      char32_t code = length == 1 ? c : length == 2 ? c & 0x1Fu : length == 3 ? c & 0x0Fu : c & 0x07u;
      for (std::size_t k = 1; k < length; ++k) {
        const auto next = static_cast<unsigned char>(text_[i + k]);
        if ((next & 0xC0u) != 0x80u) return failAt(i, "malformed UTF-8"), false;
        code = (code << 6) | (next & 0x3Fu);
      }
      if (!isXmlChar(code)) return failAt(i, "a character XML 1.0 forbids"), false;
      i += length;
    }
    return true;
  }
  static bool isXmlChar(char32_t c) {
    return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
           (c >= 0x10000 && c <= 0x10FFFF);
  }
  static bool isNameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == ':';
  }

  void skipSpace() {
    while (at_ < text_.size() &&
           (text_[at_] == ' ' || text_[at_] == '\n' || text_[at_] == '\t' || text_[at_] == '\r'))
      ++at_;
  }
  std::string name() {
    const std::size_t start = at_;
    while (at_ < text_.size() && isNameChar(text_[at_])) ++at_;
    return text_.substr(start, at_ - start);
  }

  /// A reference after '&': appends what it stands for.
  bool reference(std::string& out) {
    const std::size_t end = text_.find(';', at_);
    if (end == std::string::npos) return fail("'&' without ';'");
    const std::string ref = text_.substr(at_ + 1, end - at_ - 1);
    static const std::map<std::string, std::string> kEntities{
        {"amp", "&"}, {"lt", "<"}, {"gt", ">"}, {"quot", "\""}, {"apos", "'"}};
    if (const auto e = kEntities.find(ref); e != kEntities.end()) {
      out += e->second;
    } else if (ref.size() > 1 && ref[0] == '#') {
      const bool hex = ref[1] == 'x';
      const std::string digits = ref.substr(hex ? 2 : 1);
      if (digits.empty() ||
          digits.find_first_not_of(hex ? "0123456789abcdefABCDEF" : "0123456789") != std::string::npos)
        return fail("bad character reference &" + ref + ";");
      const unsigned long code = std::stoul(digits, nullptr, hex ? 16 : 10);
      if (!isXmlChar(static_cast<char32_t>(code))) return fail("a reference to a character XML forbids");
      out += code < 0x80 ? std::string(1, static_cast<char>(code)) : std::string("?");
    } else {
      return fail("unknown entity &" + ref + ";");
    }
    at_ = end + 1;
    return true;
  }

  bool element(XmlElement& out) {
    if (at_ >= text_.size() || text_[at_] != '<') return fail("expected '<'");
    ++at_;
    out.name = name();
    if (out.name.empty()) return fail("an element without a name");
    for (;;) {
      const std::size_t before = at_;
      skipSpace();
      if (at_ >= text_.size()) return fail("unterminated start tag");
      if (text_.compare(at_, 2, "/>") == 0) {
        at_ += 2;
        return true;
      }
      if (text_[at_] == '>') {
        ++at_;
        break;
      }
      if (at_ == before) return fail("no space before an attribute");
      const std::string attribute = name();
      if (attribute.empty()) return fail("a bad attribute");
      if (at_ >= text_.size() || text_[at_] != '=') return fail("attribute without '='");
      ++at_;
      if (at_ >= text_.size() || (text_[at_] != '"' && text_[at_] != '\'')) return fail("unquoted attribute");
      const char quote = text_[at_++];
      std::string value;
      while (at_ < text_.size() && text_[at_] != quote) {
        if (text_[at_] == '<') return fail("'<' in an attribute value");
        if (text_[at_] == '&') {
          if (!reference(value)) return false;
        } else {
          value += text_[at_++];
        }
      }
      if (at_ >= text_.size()) return fail("unterminated attribute value");
      ++at_;
      if (!out.attributes.emplace(attribute, value).second)
        return fail("attribute " + attribute + " repeated");
    }
    // Content up to the matching end tag.
    for (;;) {
      if (at_ >= text_.size()) return fail("no end tag for <" + out.name + ">");
      if (text_.compare(at_, 2, "</") == 0) {
        at_ += 2;
        if (name() != out.name) return fail("end tag does not match <" + out.name + ">");
        skipSpace();
        if (at_ >= text_.size() || text_[at_] != '>') return fail("unterminated end tag");
        ++at_;
        return true;
      }
      if (text_[at_] == '<') {
        if (text_.compare(at_, 2, "<!") == 0 || text_.compare(at_, 2, "<?") == 0)
          return fail("comments, CDATA and processing instructions are not expected");
        XmlElement child;
        if (!element(child)) return false;
        out.children.push_back(std::move(child));
      } else if (text_[at_] == '&') {
        if (!reference(out.text)) return false;
      } else {
        if (text_.compare(at_, 3, "]]>") == 0) return fail("']]>' in text");
        out.text += text_[at_++];
      }
    }
  }

  const std::string& text_;
  std::size_t at_ = 0;
  std::string error_;
};

// ---------------------------------------------------------------------------------------------------------
// The formats' grammars.

/// Checks a JUnit report: well-formed, testsuites > testsuite > testcase, the counts add up.
inline void expectValidJunit(const std::string& xml, std::size_t criteria) {
  XmlChecker checker(xml);
  const std::optional<XmlElement> root = checker.parse();
  ASSERT_TRUE(root) << checker.error() << "\n" << xml;
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", 0), 0u);
  ASSERT_EQ(root->name, "testsuites");
  ASSERT_EQ(root->children.size(), 1u);
  const XmlElement& suite = root->children.front();
  ASSERT_EQ(suite.name, "testsuite");
  std::size_t tests = 0, failures = 0, errors = 0;
  for (const XmlElement& child : suite.children) {
    if (child.name == "properties") continue;
    ASSERT_EQ(child.name, "testcase");
    ++tests;
    EXPECT_EQ(child.attributes.count("classname"), 1u);
    EXPECT_EQ(child.attributes.count("name"), 1u);
    EXPECT_EQ(child.attributes.at("time"), "0");
    for (const XmlElement& outcome : child.children) {
      ASSERT_TRUE(outcome.name == "failure" || outcome.name == "error") << outcome.name;
      (outcome.name == "failure" ? failures : errors) += 1;
      EXPECT_EQ(outcome.attributes.count("message"), 1u);
      EXPECT_FALSE(outcome.text.empty());
    }
  }
  EXPECT_EQ(tests, criteria);
  for (const XmlElement* counted : {&*root, &suite}) {
    EXPECT_EQ(counted->attributes.at("tests"), std::to_string(tests));
    EXPECT_EQ(counted->attributes.at("failures"), std::to_string(failures));
    EXPECT_EQ(counted->attributes.at("errors"), std::to_string(errors));
    EXPECT_EQ(counted->attributes.at("time"), "0");
  }
  EXPECT_EQ(root->attributes.count("skipped"), 0u);  // junit-10.xsd has no skipped on <testsuites>
  EXPECT_EQ(suite.attributes.at("skipped"), "0");
}

/// What `xmllint --schema tests/e2e/junit-10.xsd` says of `xml`: "" when it validates, else its messages.
inline std::string junitSchemaErrors(const std::string& xml) {
  char name[] = "/tmp/grader-junit-XXXXXX";
  const int fd = ::mkstemp(name);
  if (fd < 0) return "cannot create a temporary file";
  ::close(fd);
  std::ofstream(name, std::ios::binary) << xml;
  const std::string command = std::string("xmllint --noout --schema '") + GRADER_SOURCE_DIR +
                              "/tests/e2e/junit-10.xsd' '" + name + "' 2>&1";
  std::string output;
  int status = -1;
  if (FILE* pipe = ::popen(command.c_str(), "r")) {
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
    status = ::pclose(pipe);
  }
  std::remove(name);
  return status == 0 ? "" : "xmllint (status " + std::to_string(status) + "): " + output;
}

/// Checks a Gradescope results.json: every key Gradescope reads, with its type and allowed values.
inline void expectValidGradescope(const nlohmann::json& r, std::size_t criteria) {
  const std::vector<std::string> visibilities{"hidden", "after_due_date", "after_published", "visible"};
  ASSERT_TRUE(r.is_object());
  ASSERT_TRUE(r.contains("score") && r.at("score").is_number());
  ASSERT_TRUE(r.contains("output") && r.at("output").is_string());
  ASSERT_TRUE(r.contains("visibility") && r.at("visibility").is_string());
  EXPECT_THAT(visibilities, testing::Contains(r.at("visibility").get<std::string>()));
  ASSERT_TRUE(r.contains("stdout_visibility") && r.at("stdout_visibility").is_string());
  EXPECT_THAT(visibilities, testing::Contains(r.at("stdout_visibility").get<std::string>()));
  EXPECT_FALSE(r.contains("execution_time"));  // left out: the output stays deterministic
  ASSERT_TRUE(r.contains("tests") && r.at("tests").is_array());
  ASSERT_EQ(r.at("tests").size(), criteria);
  double sum = 0.0;
  for (const nlohmann::json& t : r.at("tests")) {
    ASSERT_TRUE(t.contains("name") && t.at("name").is_string()) << t;
    ASSERT_TRUE(t.contains("score") && t.at("score").is_number()) << t;
    ASSERT_TRUE(t.contains("max_score") && t.at("max_score").is_number()) << t;
    ASSERT_TRUE(t.contains("status") && t.at("status").is_string()) << t;
    EXPECT_THAT((std::vector<std::string>{"passed", "failed"}),
                testing::Contains(t.at("status").get<std::string>()));
    ASSERT_TRUE(t.contains("output") && t.at("output").is_string()) << t;
    ASSERT_TRUE(t.contains("visibility") && t.at("visibility").is_string()) << t;
    EXPECT_LE(t.at("score").get<double>(), t.at("max_score").get<double>());
    sum += t.at("score").get<double>();
  }
  EXPECT_DOUBLE_EQ(sum, r.at("score").get<double>());
}

/// One parsed workflow command.
struct Annotation {
  std::string command, file, title, message;
  int line = 0;
};

/// Checks that every line is `::(error|warning|notice) file=...,line=N,title=...::MESSAGE` with GitHub's
/// escaping (no raw CR/LF anywhere, no raw ':' or ',' in properties, every '%' starting an escape), and
/// returns them with the escapes undone.
inline std::vector<Annotation> parseAnnotations(const std::string& text) {
  static const std::regex kLine(
      R"(^::(error|warning|notice) file=([^,:\r\n]+),line=([1-9][0-9]*),title=([^,:\r\n]*)::([^\r\n]*)$)");
  static const std::regex kPercent(R"(%(?!25|0D|0A|3A|2C))");
  const auto unescape = [](std::string s) {
    for (const auto& [from, to] :
         {std::pair{"%0D", "\r"}, {"%0A", "\n"}, {"%3A", ":"}, {"%2C", ","}, {"%25", "%"}}) {
      for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
        s.replace(at, 3, to);
    }
    return s;
  };
  std::vector<Annotation> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    EXPECT_TRUE(std::regex_match(line, m, kLine)) << "not a workflow command: " << line;
    if (m.empty()) continue;
    EXPECT_FALSE(std::regex_search(line, kPercent)) << "a '%' that is not an escape: " << line;
    out.push_back({m[1], unescape(m[2]), unescape(m[4]), unescape(m[5]), std::stoi(m[3])});
  }
  EXPECT_TRUE(text.empty() || text.back() == '\n');
  return out;
}

}  // namespace grader::e2e
