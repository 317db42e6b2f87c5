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

vec3 calculaColor()
{
    vec4 vertSCO = view * TG * vec4(vertex, 1.0);
    vec3 normSCO = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vertSCO.xyz);

    vec3 color = llumAmbient * matamb;
    if (dot(normSCO, L) < 0.0)
        return color;
    color += colFocus * matdiff * dot(normSCO, L);
    vec3 R = reflect(-L, normSCO);
    vec3 V = normalize(-vertSCO.xyz);
    if (dot(R, V) < 0.0 || matshin == 0.0)
        return color;
    return color + colFocus * matspec * pow(dot(R, V), matshin);
}

void main()
{
    fcolor = calculaColor();
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
