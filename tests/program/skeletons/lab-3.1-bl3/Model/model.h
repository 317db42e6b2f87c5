// Course support code (written for the shader-grader's samples): a small Wavefront OBJ reader that lays a
// model out as the lab's vertex buffers, one value per corner of every triangle.
#ifndef MODEL_H
#define MODEL_H

#include <string>
#include <vector>

class Model {
 public:
  /// Reads `path` (v, vn, f with "a", "a//n" or "a/t/n" corners; polygons are fanned into triangles).
  /// Returns false, leaving the model empty, when the file cannot be read.
  bool load(const std::string &path);

  /// Per corner: 3 floats of position, 3 of normal (object space).
  const std::vector<float> &VBO_vertices() const { return vertices_; }
  const std::vector<float> &VBO_normals() const { return normals_; }
  /// Per corner: the model's material (a red plastic): 3 floats each, shininess 1 float.
  const std::vector<float> &VBO_matamb() const { return matamb_; }
  const std::vector<float> &VBO_matdiff() const { return matdiff_; }
  const std::vector<float> &VBO_matspec() const { return matspec_; }
  const std::vector<float> &VBO_matshin() const { return matshin_; }
  /// Number of corners (3 per triangle).
  int corners() const { return static_cast<int>(vertices_.size() / 3); }
  /// Bounding box of the positions.
  void boundingBox(float min[3], float max[3]) const;

 private:
  std::vector<float> vertices_, normals_, matamb_, matdiff_, matspec_, matshin_;
};

#endif
