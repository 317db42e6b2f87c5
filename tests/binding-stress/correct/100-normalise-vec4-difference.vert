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
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec4 focusSCO = view * vec4(posFocus, 1.0);
    // Tots dos punts tenen w = 1: la diferència és un vector (w = 0) i es pot normalitzar en vec4
    vec3 L = normalize(focusSCO - vertexSCO).xyz;
    vec4 N4 = transpose(inverse(view * TG)) * vec4(normal, 0.0);
    vec3 N = normalize(N4.xyz);
    vec3 V = normalize(vec4(0.0, 0.0, 0.0, 1.0) - vertexSCO).xyz;
    vec3 R = reflect(-L, N);
    float cosinus = max(0.0, dot(N, L));
    vec3 color = llumAmbient * matamb + colFocus * matdiff * cosinus;
    if (cosinus > 0.0 && matshin != 0.0)
        color = color + colFocus * matspec * pow(max(0.0, dot(R, V)), matshin);
    fcolor = color;
    gl_Position = proj * vertexSCO;
}
