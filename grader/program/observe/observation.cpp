#include "grader/program/observe/observation.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

namespace grader::program {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxLineBytes = 8u << 20;

bool equalsIgnoringCase(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

template <class T>
const T* byName(const std::vector<T>& items, const std::vector<std::string>& names) {
  for (const std::string& name : names)
    for (const T& item : items)
      if (item.name == name) return &item;
  for (const std::string& name : names)
    for (const T& item : items)
      if (equalsIgnoringCase(item.name, name)) return &item;
  return nullptr;
}

std::vector<double> numbers(const json& j) {
  std::vector<double> out;
  if (!j.is_array()) return out;
  for (const json& v : j) out.push_back(v.is_number() ? v.get<double>() : std::nan(""));
  return out;
}

template <class F>
void forEachLine(const std::filesystem::path& file, F&& f) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() > kMaxLineBytes) continue;
    json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) continue;
    try {
      f(j);
    } catch (const nlohmann::json::exception&) {
      // a line of the right shape with a value of the wrong type: skipped like any unreadable line
    }
  }
}

std::string str(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : "";
}

bool flag(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_boolean() && it->get<bool>();
}

}  // namespace

const UniformObservation* DrawObservation::uniform(const std::vector<std::string>& names) const { return byName(uniforms, names); }
const AttributeObservation* DrawObservation::attribute(const std::vector<std::string>& names) const {
  return byName(attributes, names);
}

const Phase* ProgramObservation::phase(const std::string& mark) const {
  for (const Phase& p : phases)
    if (p.mark == mark) return &p;
  return nullptr;
}

std::string withoutQtPrefix(const std::string& source) {
  // Qt puts "#define lowp" ... and "#line 1" after the #version line; the rest is the student's text.
  const std::size_t line = source.find("\n#line 1\n");
  if (line == std::string::npos || source.find("#define lowp") == std::string::npos) return source;
  const std::size_t version = source.find("#version");
  const std::size_t versionEnd = version == std::string::npos ? std::string::npos : source.find('\n', version);
  const std::string versionLine = version == std::string::npos ? "" : source.substr(version, versionEnd - version);
  return versionLine + source.substr(line + 8);
}

ProgramObservation readObservation(const std::filesystem::path& eventsFile, const std::filesystem::path& spyLog) {
  ProgramObservation out;
  forEachLine(eventsFile, [&](const json& e) {
    const std::string event = str(e, "event");
    if (event == "started") out.events.started = true;
    else if (event == "window") {
      if (e.contains("gl") && e.at("gl").is_null() && out.events.windows.size() < 8) out.events.windows.push_back(str(e, "class").substr(0, 100));
    } else if (event == "shown") out.events.shown = true;
    else if (event == "first-frame") out.events.firstFrame = true;
    else if (event == "no-first-frame") out.events.noFirstFrame = true;
    else if (event == "no-gl-widget") out.events.noGlWidget = true;
    else if (event == "done") out.events.done = true;
    else if (event == "key") out.events.lastStep = "key:" + str(e, "key");
    else if (event == "grab") out.events.lastStep = "grab:" + str(e, "name");
    else if (event == "no-repaint" && out.events.lastStep.rfind("key:", 0) == 0)
      out.events.keysWithoutRepaint.push_back(out.events.lastStep.substr(4));
  });
  out.phases.push_back({"", {}});
  forEachLine(spyLog, [&](const json& e) {
    const std::string ev = str(e, "ev");
    if (ev == "mark") {
      out.phases.push_back({str(e, "name"), {}});
    } else if (ev == "program") {
      LoadedProgram p;
      p.id = e.value("program", 0);
      p.linked = flag(e, "linked");
      if (const auto shaders = e.find("shaders"); shaders != e.end() && shaders->is_array())
        for (const json& s : *shaders) {
          if (!s.is_object()) continue;
          if (str(s, "type") == "vertex") p.vertexSource = str(s, "source");
          if (str(s, "type") == "fragment") p.fragmentSource = str(s, "source");
        }
      out.programs.push_back(std::move(p));
    } else if (ev == "draw") {
      DrawObservation d;
      d.program = e.value("program", 0);
      d.vertices = static_cast<std::size_t>(std::max(0, e.value("count", 0)));
      if (const auto us = e.find("uniforms"); us != e.end() && us->is_array())
        for (const json& u : *us)
          if (u.is_object()) d.uniforms.push_back({str(u, "name"), str(u, "type"), flag(u, "set"), numbers(u.value("value", json()))});
      if (const auto as = e.find("attributes"); as != e.end() && as->is_array())
        for (const json& a : *as) {
          if (!a.is_object()) continue;
          AttributeObservation attribute{str(a, "name"), flag(a, "array"), flag(a, "readable"), flag(a, "more"), {}, {}};
          if (const auto vs = a.find("values"); vs != a.end() && vs->is_array())
            for (const json& v : *vs) attribute.values.push_back(numbers(v));
          if (const auto cs = a.find("counts"); cs != a.end() && cs->is_array())
            for (const json& c : *cs) attribute.counts.push_back(c.is_number_unsigned() ? c.get<std::size_t>() : 0);
          d.attributes.push_back(std::move(attribute));
        }
      out.phases.back().draws.push_back(std::move(d));
    } else if (ev == "end") {
      out.drawsDropped = e.value("dropped", std::size_t{0});
    }
  });
  return out;
}

}  // namespace grader::program
