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
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize(vec3(view * vec4(posFocus, 1.0)) - vec3(vertexSCO));
    vec3 V = normalize(-vec3(vertexSCO));
    vec3 R = reflect(-L, N);

    float NdotL = dot(N, L);
    float RdotV = dot(R, V);
    vec3 difus = NdotL >= 0.0 ? colFocus * matdiff * NdotL : vec3(0.0);
    vec3 especular = (NdotL >= 0.0 && RdotV >= 0.0 && matshin != 0.0)
                         ? colFocus * matspec * pow(RdotV, matshin)
                         : vec3(0.0);
    fcolor = llumAmbient * matamb + difus + especular;
    gl_Position = proj * vertexSCO;
}
