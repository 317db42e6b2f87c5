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

out vec3 fcolor;

void main()
{
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec3 NormSCO = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vertexSCO.xyz);

    vec3 colRes = 0.2 * matamb;   // una llum ambient grisa: 0.2 a cada canal
    float NL = dot(L, NormSCO);
    if (NL > 0.0)
        colRes += colFocus * matdiff * NL;
    if (NL >= 0.0 && matshin != 0.0) {
        vec3 R = reflect(-L, NormSCO);
        float RV = dot(R, normalize(-vertexSCO.xyz));
        if (RV >= 0.0)
            colRes += matspec * colFocus * pow(RV, matshin);
    }
    fcolor = colRes;
    gl_Position = proj * vertexSCO;
}
