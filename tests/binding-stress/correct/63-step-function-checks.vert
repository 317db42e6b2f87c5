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
    vec4 P = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - P.xyz);
    vec3 R = reflect(-L, N);
    vec3 V = normalize(-P.xyz);

    float NL = dot(N, L);
    float RV = max(dot(R, V), 0.0);
    float lit = step(0.0, NL);                 // 1 when the light reaches the face
    float shiny = 1.0 - step(matshin, 0.0);    // 0 for matshin == 0: no highlight
    float spec = shiny > 0.0 ? pow(RV, matshin) : 0.0;

    fcolor = llumAmbient * matamb
           + lit * colFocus * matdiff * NL
           + lit * shiny * colFocus * matspec * spec;
    gl_Position = proj * P;
}
