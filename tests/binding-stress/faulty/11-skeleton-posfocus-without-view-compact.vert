#version 330 core

in vec3 vertex;
in vec3 normal;
in vec3 matamb, matdiff, matspec;
in float matshin;

uniform mat4 proj, view, TG;
uniform vec3 posFocus;     // el MyGLWidget de l'esquelet l'envia en SCA
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main() {
  mat4 MV = view * TG;
  vec3 n = normalize(inverse(transpose(mat3(MV))) * normal);
  vec3 p = (MV * vec4(vertex, 1.0)).xyz;
  vec3 l = normalize(posFocus - p);
  float nl = dot(n, l);
  vec3 colour = llumAmbient * matamb + colFocus * matdiff * max(nl, 0.0);
  if (nl >= 0.0 && matshin != 0.0) {
    float rv = dot(reflect(-l, n), normalize(-p));
    if (rv >= 0.0) colour += matspec * colFocus * pow(rv, matshin);
  }
  fcolor = colour;
  gl_Position = proj * MV * vec4(vertex, 1.0);
}
