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
    vec4 vertSCO = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vertSCO.xyz);
    vec3 R = -reflect(L, N);  // = reflect(-L, N)
    vec3 V = normalize(-vertSCO.xyz);
    vec3 c = llumAmbient * matamb;
    if (dot(N, L) > 0.0) {
        c += colFocus * matdiff * dot(N, L);
        if (matshin > 0.0 && dot(R, V) > 0.0) c += colFocus * matspec * pow(dot(R, V), matshin);
    }
    fcolor = c;
    gl_Position = proj * vertSCO;
}
