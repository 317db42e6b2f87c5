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
uniform mat4 normalMatrix;   // glm::inverse(glm::transpose(View * TG)), sent per object

uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    vec3 N = normalize(vec3(normalMatrix * vec4(normal, 0.0)));
    vec4 P = view * TG * vec4(vertex, 1.0);
    vec3 L = normalize(vec3(view * vec4(posFocus, 1.0)) - P.xyz);

    vec3 c = llumAmbient * matamb;
    float d = dot(N, L);
    if (d > 0.0) {
        c += colFocus * matdiff * d;
        vec3 R = reflect(-L, N);
        float s = dot(R, normalize(-P.xyz));
        if (s > 0.0 && matshin != 0.0)
            c += colFocus * matspec * pow(s, matshin);
    }
    fcolor = c;
    gl_Position = proj * P;
}
