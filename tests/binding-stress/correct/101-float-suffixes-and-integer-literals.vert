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

void main()
{
    mat4 MV = view * TG;
    vec3 P = vec3(MV * vec4(vertex, 1));
    vec3 N = normalize(inverse(transpose(mat3(MV))) * normal);
    vec3 L = normalize(vec3(view * vec4(posFocus, 1)) - P);
    float d = max(dot(N, L), 0.0f);
    vec3 spec = vec3(0);
    if (d > 0.0f && matshin > 0.0f) {
        float s = max(dot(reflect(-L, N), normalize(-P)), 0.0f);
        spec = colFocus * matspec * pow(s, matshin);
    }
    fcolor = llumAmbient * matamb + colFocus * matdiff * d + spec;
    gl_Position = proj * MV * vec4(vertex, 1);
}
