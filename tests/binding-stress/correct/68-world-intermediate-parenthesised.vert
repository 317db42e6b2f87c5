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
    vec4 vertexSCA = TG * vec4(vertex, 1.0);
    vec4 vertexSCO = view * vertexSCA;
    vec3 normalSCA = inverse(transpose(mat3(TG))) * normal;
    vec3 normalSCO = normalize(inverse(transpose(mat3(view))) * normalSCA);   // view is a rotation + translation
    vec3 L = normalize(vec3(view * vec4(posFocus, 1.0)) - vec3(vertexSCO));

    vec3 color = llumAmbient * matamb;
    if (dot(normalSCO, L) > 0.0) {
        color = color + colFocus * matdiff * dot(normalSCO, L);
        if (matshin != 0.0) {
            vec3 R = reflect(-L, normalSCO);
            float rv = dot(R, normalize(vec3(-vertexSCO)));
            if (rv > 0.0) color = color + colFocus * matspec * pow(rv, matshin);
        }
    }
    fcolor = color;
    gl_Position = proj * (view * (TG * vec4(vertex, 1.0)));
}
