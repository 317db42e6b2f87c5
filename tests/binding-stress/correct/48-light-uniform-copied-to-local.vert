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
uniform vec3 lightPosition;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    vec3 focus = lightPosition;              // una còpia local: es pot tocar sense canviar l'uniform
    vec4 focusSCO = view * vec4(focus, 1.0);

    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec3 NormSCO = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize(focusSCO.xyz - vertexSCO.xyz);

    vec3 colRes = llumAmbient * matamb;
    if (dot(L, NormSCO) > 0.0) {
        colRes += colFocus * matdiff * dot(L, NormSCO);
        vec3 R = reflect(-L, NormSCO);
        vec3 V = normalize(-vertexSCO.xyz);
        if (dot(R, V) > 0.0 && matshin != 0.0)
            colRes += matspec * colFocus * pow(dot(R, V), matshin);
    }
    fcolor = colRes;
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
