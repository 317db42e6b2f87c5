#version 330 core

in vec3 vertex;
in vec3 normal;
// Material per vèrtex, amb els noms de teoria (el MyGLWidget els busca amb aquests noms)
in vec3 ka;
in vec3 kd;
in vec3 ks;
in float n;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    vec4 P = view * TG * vec4(vertex, 1.0);
    vec3 N = normalize(inverse(transpose(mat3(view * TG))) * normal);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - P.xyz);

    vec3 I = llumAmbient * ka;
    float cosPhi = dot(N, L);
    if (cosPhi > 0.0)
        I += colFocus * kd * cosPhi;
    if (cosPhi >= 0.0 && n != 0.0) {
        float cosAlpha = dot(reflect(-L, N), normalize(-P.xyz));
        if (cosAlpha >= 0.0)
            I += colFocus * ks * pow(cosAlpha, n);
    }
    fcolor = I;
    gl_Position = proj * P;
}
