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
uniform vec3 posFocus;    // focus de càmera: el MyGLWidget l'envia en SCO
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize(posFocus - vertexSCO.xyz);   // ja en SCO: sense view
    vec3 colRes = llumAmbient * matamb;
    float NL = dot(N, L);
    if (NL > 0.0)
        colRes += colFocus * matdiff * NL;
    if (NL >= 0.0 && matshin != 0.0) {
        float RV = dot(reflect(-L, N), normalize(-vertexSCO.xyz));
        if (RV >= 0.0)
            colRes += colFocus * matspec * pow(RV, matshin);
    }
    fcolor = colRes;
    gl_Position = proj * vertexSCO;
}
