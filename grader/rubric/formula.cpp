#include "grader/rubric/formula.h"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace grader::rubric {

struct Formula::Node {
  enum class Kind { Number, Name, Call, Unary, Binary } kind = Kind::Number;
  double number = 0.0;
  std::string name;  ///< Name: the value; Call: the function; Unary/Binary: the operator
  std::vector<std::shared_ptr<const Node>> operands;
  std::size_t column = 0;  ///< 1-based, for messages
};

namespace {

using Node = Formula::Node;
using NodePtr = std::shared_ptr<const Node>;

/// A formula error at a column: thrown inside this file only, turned into a Failure by parse().
struct FormulaError : std::runtime_error {
  FormulaError(const std::string& message, std::size_t column)
      : std::runtime_error(message + " at column " + std::to_string(column)) {}
};

class Parser {
 public:
  explicit Parser(const std::string& text) : text_(text) {}

  NodePtr parse() {
    NodePtr root = sum();
    skipSpaces();
    if (at_ < text_.size()) throw FormulaError("unexpected '" + std::string(1, text_[at_]) + "'", at_ + 1);
    return root;
  }

 private:
  void skipSpaces() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  bool take(char c) {
    skipSpaces();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  NodePtr binary(char op, NodePtr left, NodePtr right, std::size_t column) {
    auto node = std::make_shared<Node>();
    node->kind = Node::Kind::Binary;
    node->name = std::string(1, op);
    node->operands = {std::move(left), std::move(right)};
    node->column = column;
    return node;
  }
  NodePtr sum() {
    NodePtr left = product();
    for (;;) {
      skipSpaces();
      const std::size_t column = at_ + 1;
      if (take('+')) {
        left = binary('+', left, product(), column);
      } else if (take('-')) {
        left = binary('-', left, product(), column);
      } else {
        return left;
      }
    }
  }
  NodePtr product() {
    NodePtr left = unary();
    for (;;) {
      skipSpaces();
      const std::size_t column = at_ + 1;
      if (take('*')) {
        left = binary('*', left, unary(), column);
      } else if (take('/')) {
        left = binary('/', left, unary(), column);
      } else {
        return left;
      }
    }
  }
  NodePtr unary() {
    skipSpaces();
    const std::size_t column = at_ + 1;
    if (take('-')) {
      auto node = std::make_shared<Node>();
      node->kind = Node::Kind::Unary;
      node->name = "-";
      node->operands = {unary()};
      node->column = column;
      return node;
    }
    return primary();
  }
  NodePtr primary() {
    skipSpaces();
    const std::size_t column = at_ + 1;
    if (at_ >= text_.size()) throw FormulaError("the formula ends too early", column);
    if (take('(')) {
      NodePtr inner = sum();
      if (!take(')')) throw FormulaError("a ')' is missing", at_ + 1);
      return inner;
    }
    const char c = text_[at_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = text_.c_str() + at_;
      char* end = nullptr;
      const double value = std::strtod(begin, &end);
      if (end == begin) throw FormulaError("a number is malformed", column);
      at_ += static_cast<std::size_t>(end - begin);
      auto node = std::make_shared<Node>();
      node->number = value;
      node->column = column;
      return node;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::string name;
      while (at_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '_'))
        name += text_[at_++];
      auto node = std::make_shared<Node>();
      node->name = name;
      node->column = column;
      if (take('(')) {
        node->kind = Node::Kind::Call;
        if (!take(')')) {
          do node->operands.push_back(sum());
          while (take(','));
          if (!take(')')) throw FormulaError("a ')' is missing after the arguments of " + name, at_ + 1);
        }
      } else {
        node->kind = Node::Kind::Name;
      }
      return node;
    }
    throw FormulaError("unexpected '" + std::string(1, c) + "'", column);
  }

  const std::string& text_;
  std::size_t at_ = 0;
};

[[noreturn]] void typeError(const Node& node, const std::string& what) { throw FormulaError(what, node.column); }

FormulaValue name(const Node& node, const FormulaInputs& in) {
  const std::string& n = node.name;
  if (n == "proj") return in.proj;
  if (n == "view") return in.view;
  if (n == "TG" || n == "model") return in.model;
  if (n == "light_world") return in.lightWorld;
  if (n == "light_eye") return in.lightEye;
  if (n == "light_colour" || n == "light_color") return in.lightColour;
  if (n == "ambient") return in.ambient;
  if (n == "camera_world") return in.cameraWorld;
  if (n == "ka") return in.material.ambient;
  if (n == "kd") return in.material.diffuse;
  if (n == "ks") return in.material.specular;
  if (n == "shininess") return in.material.shininess;
  typeError(node, "unknown name '" + n + "' (known: proj, view, TG, light_world, light_eye, light_colour, ambient, "
                  "camera_world, ka, kd, ks, shininess)");
}

FormulaValue multiply(const Node& node, const FormulaValue& a, const FormulaValue& b) {
  if (const double* s = std::get_if<double>(&a))
    return std::visit([&](const auto& v) -> FormulaValue { return *s * v; }, b);
  if (const double* s = std::get_if<double>(&b))
    return std::visit([&](const auto& v) -> FormulaValue { return v * *s; }, a);
  if (const auto* m = std::get_if<glm::dmat4>(&a)) {
    if (const auto* n = std::get_if<glm::dmat4>(&b)) return *m * *n;
    if (const auto* v = std::get_if<glm::dvec4>(&b)) return *m * *v;
  }
  if (const auto* m = std::get_if<glm::dmat3>(&a)) {
    if (const auto* n = std::get_if<glm::dmat3>(&b)) return *m * *n;
    if (const auto* v = std::get_if<glm::dvec3>(&b)) return *m * *v;
  }
  if (const auto* u = std::get_if<glm::dvec3>(&a))
    if (const auto* v = std::get_if<glm::dvec3>(&b)) return *u * *v;
  if (const auto* u = std::get_if<glm::dvec4>(&a))
    if (const auto* v = std::get_if<glm::dvec4>(&b)) return *u * *v;
  typeError(node, std::string("a ") + formulaTypeName(a) + " cannot be multiplied by a " + formulaTypeName(b));
}

FormulaValue addOrSubtract(const Node& node, const FormulaValue& a, const FormulaValue& b, double sign) {
  if (a.index() == b.index())
    return std::visit([&](const auto& x) -> FormulaValue { return x + sign * std::get<std::decay_t<decltype(x)>>(b); }, a);
  if (const double* s = std::get_if<double>(&b)) {
    if (const auto* v = std::get_if<glm::dvec3>(&a)) return *v + sign * *s;
    if (const auto* v = std::get_if<glm::dvec4>(&a)) return *v + sign * *s;
  }
  typeError(node, std::string("a ") + formulaTypeName(a) + " and a " + formulaTypeName(b) + " cannot be added");
}

double scalarOf(const Node& node, const FormulaValue& v) {
  if (const double* s = std::get_if<double>(&v)) return *s;
  typeError(node, std::string("a number is needed here, not a ") + formulaTypeName(v));
}

FormulaValue call(const Node& node, const std::vector<FormulaValue>& args) {
  const std::string& f = node.name;
  const auto arity = [&](std::size_t n) {
    if (args.size() != n) typeError(node, f + "() takes " + std::to_string(n) + " argument(s)");
  };
  if (f == "inverse" || f == "transpose") {
    arity(1);
    if (const auto* m = std::get_if<glm::dmat4>(&args[0])) return f == "inverse" ? glm::inverse(*m) : glm::transpose(*m);
    if (const auto* m = std::get_if<glm::dmat3>(&args[0])) return f == "inverse" ? glm::inverse(*m) : glm::transpose(*m);
    typeError(node, f + "() takes a mat3 or a mat4");
  }
  if (f == "mat3") {
    arity(1);
    if (const auto* m = std::get_if<glm::dmat4>(&args[0])) return glm::dmat3(*m);
    if (const auto* m = std::get_if<glm::dmat3>(&args[0])) return *m;
    typeError(node, "mat3() takes a mat3 or a mat4");
  }
  if (f == "mat4") {
    arity(1);
    if (const auto* m = std::get_if<glm::dmat3>(&args[0])) return glm::dmat4(*m);
    if (const auto* m = std::get_if<glm::dmat4>(&args[0])) return *m;
    typeError(node, "mat4() takes a mat3 or a mat4");
  }
  if (f == "vec3") {
    if (args.size() == 1) {
      if (const auto* v = std::get_if<glm::dvec4>(&args[0])) return glm::dvec3(*v);
      if (const auto* v = std::get_if<glm::dvec3>(&args[0])) return *v;
      return glm::dvec3(scalarOf(node, args[0]));
    }
    arity(3);
    return glm::dvec3(scalarOf(node, args[0]), scalarOf(node, args[1]), scalarOf(node, args[2]));
  }
  if (f == "vec4") {
    arity(2);
    const auto* v = std::get_if<glm::dvec3>(&args[0]);
    if (v == nullptr) typeError(node, "vec4() takes a vec3 and a number");
    return glm::dvec4(*v, scalarOf(node, args[1]));
  }
  if (f == "normalize" || f == "length") {
    arity(1);
    if (const auto* v = std::get_if<glm::dvec3>(&args[0]))
      return f == "normalize" ? FormulaValue(glm::normalize(*v)) : FormulaValue(glm::length(*v));
    if (const auto* v = std::get_if<glm::dvec4>(&args[0]))
      return f == "normalize" ? FormulaValue(glm::normalize(*v)) : FormulaValue(glm::length(*v));
    typeError(node, f + "() takes a vec3 or a vec4");
  }
  typeError(node, "unknown function '" + f + "' (known: inverse, transpose, mat3, mat4, vec3, vec4, normalize, length)");
}

FormulaValue evaluateNode(const Node& node, const FormulaInputs& in) {
  switch (node.kind) {
    case Node::Kind::Number: return node.number;
    case Node::Kind::Name: return name(node, in);
    case Node::Kind::Unary: return multiply(node, -1.0, evaluateNode(*node.operands[0], in));
    case Node::Kind::Call: {
      std::vector<FormulaValue> args;
      for (const NodePtr& a : node.operands) args.push_back(evaluateNode(*a, in));
      return call(node, args);
    }
    case Node::Kind::Binary: {
      const FormulaValue a = evaluateNode(*node.operands[0], in);
      const FormulaValue b = evaluateNode(*node.operands[1], in);
      if (node.name == "*") return multiply(node, a, b);
      if (node.name == "/") return multiply(node, a, 1.0 / scalarOf(node, b));
      return addOrSubtract(node, a, b, node.name == "+" ? 1.0 : -1.0);
    }
  }
  return 0.0;
}

}  // namespace

Formula::Formula() = default;
Formula::~Formula() = default;
Formula::Formula(const Formula& other) = default;
Formula& Formula::operator=(const Formula& other) = default;
Formula::Formula(Formula&&) noexcept = default;
Formula& Formula::operator=(Formula&&) noexcept = default;

Result<Formula> Formula::parse(const std::string& text) {
  try {
    Formula formula;
    formula.text_ = text;
    formula.root_ = Parser(text).parse();
    (void)formula.evaluate(FormulaInputs{});  // checks every name and type once
    return formula;
  } catch (const FormulaError& e) {
    return fail(e.what());
  }
}

FormulaValue Formula::evaluate(const FormulaInputs& inputs) const {
  return root_ ? evaluateNode(*root_, inputs) : FormulaValue(0.0);
}

const char* formulaTypeName(const FormulaValue& value) {
  switch (value.index()) {
    case 0: return "float";
    case 1: return "vec3";
    case 2: return "vec4";
    case 3: return "mat3";
    default: return "mat4";
  }
}

FormulaInputs formulaInputs(const Scenario& scenario, std::size_t object, LightSpace lightSpace) {
  FormulaInputs in;
  in.proj = scenario.projection;
  in.view = scenario.view;
  in.model = scenario.objects[object].model;
  const glm::dmat4 eyeToWorld = glm::inverse(scenario.view);
  if (lightSpace == LightSpace::World) {
    in.lightWorld = scenario.light.position;
    in.lightEye = glm::dvec3(scenario.view * glm::dvec4(scenario.light.position, 1.0));
  } else {
    in.lightEye = scenario.light.position;
    in.lightWorld = glm::dvec3(eyeToWorld * glm::dvec4(scenario.light.position, 1.0));
  }
  in.lightColour = scenario.light.colour;
  in.ambient = scenario.light.ambient;
  in.cameraWorld = glm::dvec3(eyeToWorld[3]);
  in.material = scenario.objects[object].material;
  return in;
}

}  // namespace grader::rubric
