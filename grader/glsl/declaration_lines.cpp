#include "grader/glsl/declaration_lines.h"

namespace grader::glsl {
namespace {

bool isIdentifierStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isIdentifierPart(char c) {
  return isIdentifierStart(c) || isDigit(c);
}

/// Walks the text one token at a time, keeping the line and the nesting that decides "global scope".
class GlobalScopeScanner {
 public:
  explicit GlobalScopeScanner(std::string_view text) : text_(text) {}

  std::map<std::string, int, std::less<>> run() {
    while (position_ < text_.size()) step();
    return lines_;
  }

 private:
  char peek(std::size_t ahead = 0) const {
    return position_ + ahead < text_.size() ? text_[position_ + ahead] : '\0';
  }

  void advance() {
    if (text_[position_] == '\n') {
      ++line_;
      atLineStart_ = true;
    }
    ++position_;
  }

  void skipLineComment() {
    while (position_ < text_.size() && peek() != '\n') advance();
  }

  void skipBlockComment() {
    advance();
    advance();
    while (position_ < text_.size() && !(peek() == '*' && peek(1) == '/')) advance();
    if (position_ < text_.size()) {
      advance();
      advance();
    }
  }

  /// A preprocessor line, with its backslash continuations.
  void skipDirective() {
    while (position_ < text_.size() && peek() != '\n') {
      if (peek() == '\\' && peek(1) == '\n') advance();
      advance();
    }
  }

  void step() {
    const char c = peek();
    if (c == '\n' || c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      advance();
      return;
    }
    if (c == '/' && peek(1) == '/') return skipLineComment();
    if (c == '/' && peek(1) == '*') return skipBlockComment();
    const bool startsLine = atLineStart_;
    atLineStart_ = false;
    if (c == '#' && startsLine) return skipDirective();
    if (isIdentifierStart(c)) return identifier();
    if (isDigit(c) || (c == '.' && isDigit(peek(1)))) return number();
    punctuation(c);
    advance();
  }

  void identifier() {
    const std::size_t start = position_;
    while (position_ < text_.size() && isIdentifierPart(peek())) advance();
    if (braceDepth_ == 0 && parenDepth_ == 0 && !inInitialiser_) {
      lines_.try_emplace(std::string(text_.substr(start, position_ - start)), line_);
    }
  }

  void number() {
    while (position_ < text_.size()) {
      const char c = peek();
      const bool exponentSign =
          (c == '+' || c == '-') && (text_[position_ - 1] == 'e' || text_[position_ - 1] == 'E');
      if (!isIdentifierPart(c) && c != '.' && !exponentSign) break;
      advance();
    }
  }

  void punctuation(char c) {
    switch (c) {
      case '{':
        ++braceDepth_;
        break;
      case '}':
        if (braceDepth_ > 0) --braceDepth_;
        if (braceDepth_ == 0) inInitialiser_ = false;  // end of a function, struct or block
        break;
      case '(':
      case '[':
        ++parenDepth_;
        break;
      case ')':
      case ']':
        if (parenDepth_ > 0) --parenDepth_;
        break;
      case '=':
        if (braceDepth_ == 0 && parenDepth_ == 0) inInitialiser_ = true;
        break;
      case ',':
      case ';':
        if (braceDepth_ == 0 && parenDepth_ == 0) inInitialiser_ = false;
        break;
      default:
        break;
    }
  }

  std::string_view text_;
  std::size_t position_ = 0;
  int line_ = 1;
  bool atLineStart_ = true;
  int braceDepth_ = 0;
  int parenDepth_ = 0;
  bool inInitialiser_ = false;
  std::map<std::string, int, std::less<>> lines_;
};

}  // namespace

std::map<std::string, int, std::less<>> findGlobalDeclarationLines(std::string_view text) {
  return GlobalScopeScanner(text).run();
}

}  // namespace grader::glsl
