#include "model.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace {

struct Corner {
  int position = -1;
  int normal = -1;
};

/// "7", "7//3", "7/2/3" (1-based; negative counts from the end).
Corner parseCorner(const std::string &text, int positions, int normals) {
  Corner c;
  std::stringstream in(text);
  std::string part;
  int field = 0;
  while (std::getline(in, part, '/')) {
    if (!part.empty()) {
      int index = std::stoi(part);
      if (field == 0) c.position = index > 0 ? index - 1 : positions + index;
      if (field == 2) c.normal = index > 0 ? index - 1 : normals + index;
    }
    ++field;
  }
  return c;
}

}  // namespace

bool Model::load(const std::string &path) {
  vertices_.clear();
  normals_.clear();
  matamb_.clear();
  matdiff_.clear();
  matspec_.clear();
  matshin_.clear();
  std::ifstream file(path);
  if (!file) return false;
  std::vector<float> v, vn;
  std::string line;
  while (std::getline(file, line)) {
    std::stringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "v" || tag == "vn") {
      float x = 0, y = 0, z = 0;
      in >> x >> y >> z;
      std::vector<float> &target = tag == "v" ? v : vn;
      target.insert(target.end(), {x, y, z});
    } else if (tag == "f") {
      std::vector<Corner> polygon;
      std::string corner;
      while (in >> corner)
        polygon.push_back(parseCorner(corner, static_cast<int>(v.size() / 3), static_cast<int>(vn.size() / 3)));
      for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
        const Corner tri[3] = {polygon[0], polygon[i], polygon[i + 1]};
        // A face without normals gets its flat normal.
        float flat[3] = {0, 0, 0};
        if (tri[0].normal < 0) {
          const float *a = &v[3 * tri[0].position], *b = &v[3 * tri[1].position], *c = &v[3 * tri[2].position];
          const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
          const float w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
          flat[0] = u[1] * w[2] - u[2] * w[1];
          flat[1] = u[2] * w[0] - u[0] * w[2];
          flat[2] = u[0] * w[1] - u[1] * w[0];
          const float length = std::sqrt(flat[0] * flat[0] + flat[1] * flat[1] + flat[2] * flat[2]);
          for (float &f : flat) f = length > 0 ? f / length : 0;
        }
        for (const Corner &k : tri) {
          vertices_.insert(vertices_.end(), v.begin() + 3 * k.position, v.begin() + 3 * k.position + 3);
          if (k.normal >= 0)
            normals_.insert(normals_.end(), vn.begin() + 3 * k.normal, vn.begin() + 3 * k.normal + 3);
          else
            normals_.insert(normals_.end(), flat, flat + 3);
          matamb_.insert(matamb_.end(), {0.1f, 0.02f, 0.02f});
          matdiff_.insert(matdiff_.end(), {0.7f, 0.1f, 0.1f});
          matspec_.insert(matspec_.end(), {1.0f, 1.0f, 1.0f});
          matshin_.push_back(60.0f);
        }
      }
    }
  }
  return !vertices_.empty();
}

void Model::boundingBox(float min[3], float max[3]) const {
  for (int a = 0; a < 3; ++a) {
    min[a] = vertices_.empty() ? 0 : vertices_[a];
    max[a] = min[a];
  }
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const int a = static_cast<int>(i % 3);
    min[a] = std::fmin(min[a], vertices_[i]);
    max[a] = std::fmax(max[a], vertices_[i]);
  }
}
