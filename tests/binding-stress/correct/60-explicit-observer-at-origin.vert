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

const vec3 obsSCO = vec3(0.0, 0.0, 0.0);   // en SCO l'observador és a l'origen

void main()
{
    vec3 P = (view * TG * vec4(vertex, 1.0)).xyz;
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 focusSCO = (view * vec4(posFocus, 1.0)).xyz;
    vec3 L = normalize(focusSCO - P);
    vec3 V = normalize(obsSCO - P);

    vec3 c = llumAmbient * matamb;
    float cosPhi = dot(L, N);
    if (cosPhi > 0.0) {
        c += colFocus * matdiff * cosPhi;
        vec3 R = normalize(reflect(-L, N));
        float cosAlpha = dot(R, V);
        if (cosAlpha > 0.0 && matshin > 0.0)
            c += colFocus * matspec * pow(cosAlpha, matshin);
    }
    fcolor = c;
    gl_Position = proj * vec4(P, 1.0);
}
