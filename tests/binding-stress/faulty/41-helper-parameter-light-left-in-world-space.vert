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

uniform vec3 posFocus;    // SCA
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

// The parameter hides the uniform of the same name.
vec3 Phong(vec3 posFocus, vec3 vertSCO, vec3 NormSCO)
{
    vec3 L = normalize(posFocus - vertSCO);
    vec3 colRes = llumAmbient * matamb;
    float dif = dot(NormSCO, L);
    if (dif > 0.0) {
        colRes += colFocus * matdiff * dif;
        vec3 R = reflect(-L, NormSCO);
        vec3 V = normalize(-vertSCO);
        float spec = dot(R, V);
        if (spec > 0.0 && matshin > 0.0)
            colRes += colFocus * matspec * pow(spec, matshin);
    }
    return colRes;
}

void main()
{
    vec3 vertSCO = (view * TG * vec4(vertex, 1.0)).xyz;
    vec3 NormSCO = normalize(inverse(transpose(mat3(view * TG))) * normal);
    fcolor = Phong(posFocus, vertSCO, NormSCO);
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
