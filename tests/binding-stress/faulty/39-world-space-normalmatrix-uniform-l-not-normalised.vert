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
uniform mat3 normalMatrix;   // inverseTranspose(mat3(TG)): tot en SCA
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    vec3 v = vec3(TG * vec4(vertex, 1.0));
    vec3 N = normalize(normalMatrix * normal);
    vec3 L = posFocus - v;   // sense normalitzar
    vec3 V = normalize(vec3(inverse(view) * vec4(0.0, 0.0, 0.0, 1.0)) - v);

    vec3 c = llumAmbient * matamb;
    float NL = dot(N, L);
    if (NL > 0.0) c += colFocus * matdiff * NL;
    if (NL >= 0.0 && matshin != 0.0) {
        float RV = dot(reflect(-L, N), V);
        if (RV >= 0.0) c += colFocus * matspec * pow(RV, matshin);
    }
    fcolor = c;
    gl_Position = proj * view * vec4(v, 1.0);
}
