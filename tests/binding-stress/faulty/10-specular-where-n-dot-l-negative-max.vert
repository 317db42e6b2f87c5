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
    vec4 vSCO = view * TG * vec4(vertex, 1.0);
    vec3 n = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 l = normalize((view * vec4(posFocus, 1.0)).xyz - vSCO.xyz);
    vec3 v = normalize(-vSCO.xyz);
    vec3 r = reflect(-l, n);

    vec3 color = llumAmbient * matamb + colFocus * matdiff * max(dot(n, l), 0.0);
    if (matshin > 0.0)
        color += colFocus * matspec * pow(max(dot(r, v), 0.0), matshin);

    fcolor = color;
    gl_Position = proj * vSCO;
}
