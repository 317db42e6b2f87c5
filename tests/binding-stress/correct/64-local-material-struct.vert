#version 330 core

struct Material {
    vec3 ka;
    vec3 kd;
    vec3 ks;
    float shininess;
};

in vec3 vertex;
in vec3 normal;
in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

vec3 phong(Material m, vec3 N, vec3 L, vec3 V)
{
    vec3 c = llumAmbient * m.ka;
    float nl = dot(N, L);
    if (nl > 0.0) c += colFocus * m.kd * nl;
    if (nl >= 0.0 && m.shininess != 0.0) {
        float rv = dot(reflect(-L, N), V);
        if (rv >= 0.0) c += colFocus * m.ks * pow(rv, m.shininess);
    }
    return c;
}

void main()
{
    Material mat = Material(matamb, matdiff, matspec, matshin);
    vec4 P = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - P.xyz);
    fcolor = phong(mat, N, L, normalize(-P.xyz));
    gl_Position = proj * P;
}
