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

// Prototips: les funcions es defineixen després del main
vec3 ambient();
vec3 difusa(vec3 N, vec3 L);
vec3 especular(vec3 N, vec3 L, vec3 V);

void main()
{
    vec4 vSCO = view * TG * vec4(vertex, 1.0);
    vec3 N = inverse(transpose(mat3(view * TG))) * normal;
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vSCO.xyz);
    vec3 V = normalize(-vSCO.xyz);
    fcolor = ambient() + difusa(N, L) + especular(N, L, V);
    gl_Position = proj * vSCO;
}

vec3 ambient()
{
    return llumAmbient * matamb;
}

vec3 difusa(vec3 N, vec3 L)
{
    return colFocus * matdiff * max(0.0, dot(N, L));
}

vec3 especular(vec3 N, vec3 L, vec3 V)
{
    if (dot(N, L) <= 0.0 || matshin == 0.0) return vec3(0.0);
    vec3 R = reflect(-L, N);
    return colFocus * matspec * pow(max(0.0, dot(R, V)), matshin);
}
