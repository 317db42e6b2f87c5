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
uniform vec3 posFocusSCO;    // el MyGLWidget l'envia ja en SCO
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize(posFocusSCO - vertexSCO.xyz);
    vec3 V = normalize(-vertexSCO.xyz);
    float NL = dot(N, L);

    vec3 colRes = llumAmbient * matamb + colFocus * matdiff * max(NL, 0.0);
    if (NL >= 0.0)
        colRes += colFocus * matspec * pow(max(dot(reflect(-L, N), V), 0.0), matshin);
    fcolor = colRes;
    gl_Position = proj * vertexSCO;
}
