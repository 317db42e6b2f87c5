#version 330 core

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

vec4 puntSCO(vec3 p) { return view * TG * vec4(p, 1.0); }
vec3 normalSCO(vec3 n) { return normalize(inverse(transpose(mat3(view * TG))) * n); }
vec3 focusSCO() { return vec3(view * vec4(posFocus, 1.0)); }

void main()
{
    vec3 P = puntSCO(vertex).xyz;
    vec3 N = normalSCO(normal);
    vec3 L = normalize(focusSCO() - P);
    vec3 R = reflect(-L, N);
    vec3 V = normalize(-P);
    float d = max(dot(N, L), 0.0);
    float s = (d > 0.0 && matshin > 0.0) ? pow(max(dot(R, V), 0.0), matshin) : 0.0;
    fcolor = llumAmbient * matamb + colFocus * (matdiff * d + matspec * s);
    gl_Position = proj * puntSCO(vertex);
}
