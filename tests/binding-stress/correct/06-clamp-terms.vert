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
    mat4 MV = view * TG;
    vec3 P = vec3(MV * vec4(vertex, 1.0));
    vec3 Nrm = normalize(inverse(transpose(mat3(MV))) * normal);
    vec3 Lf = normalize(vec3(view * vec4(posFocus, 1.0)) - P);

    float difus = clamp(dot(Nrm, Lf), 0.0, 1.0);
    float espec = 0.0;
    if (dot(Nrm, Lf) >= 0.0 && matshin != 0.0) {
        vec3 R = reflect(-Lf, Nrm);
        espec = pow(clamp(dot(R, normalize(-P)), 0.0, 1.0), matshin);
    }
    fcolor = llumAmbient * matamb + colFocus * (matdiff * difus + matspec * espec);
    gl_Position = proj * MV * vec4(vertex, 1.0);
}
