# version 330 core
// Phong per vertex, everything in eye space.
in vec3 vertex;
in vec3 N;
in vec3 matamb, matdiff, matspec;
in float matshin;

uniform mat4 Proj, View, TG;
uniform vec4 posFocus;      // scene light, world space, w = 1
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main() {
  mat4 modelView = View * TG;
  vec3 n = normalize(transpose(inverse(mat3(modelView))) * N);
  vec3 p = (modelView * vec4(vertex, 1.0)).xyz;
  vec3 l = normalize((View * posFocus).xyz - p);
  float nl = dot(n, l);
  vec3 colour = llumAmbient * matamb + colFocus * matdiff * max(nl, 0.0);
  if (nl >= 0.0 && matshin != 0.0) {
    float rv = dot(reflect(-l, n), normalize(-p));
    if (rv >= 0.0) colour += matspec * colFocus * pow(rv, matshin);
  }
  fcolor = colour;
  gl_Position = Proj * modelView * vec4(vertex, 1.0);
}
