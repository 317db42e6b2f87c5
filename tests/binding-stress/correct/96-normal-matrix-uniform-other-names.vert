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
uniform mat3 matNormal;   // inverse(transpose(mat3(view * TG))), calculada a MyGLWidget

uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    vec4 vertSCO = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(matNormal * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vertSCO.xyz);
    vec3 color = llumAmbient * matamb;
    float NL = dot(N, L);
    if (NL > 0.0) {
        color += colFocus * matdiff * NL;
        float RV = dot(reflect(-L, N), normalize(-vertSCO.xyz));
        if (RV > 0.0 && matshin != 0.0) color += colFocus * matspec * pow(RV, matshin);
    }
    fcolor = color;
    gl_Position = proj * vertSCO;
}
