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
uniform mat3 NormalMatrix;   // MyGLWidget: glm::inverseTranspose(glm::mat3(TG)), calculat un cop per objecte
uniform vec3 posFocus;       // SCA
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

// Il·luminació en SCA: la NormalMatrix només porta TG, i l'observador és inverse(view) * (0,0,0,1).
void main()
{
    vec4 vertSCA = TG * vec4(vertex, 1.0);
    vec3 NSCA = normalize(NormalMatrix * normal);
    vec3 obs = vec3(inverse(view)[3]);
    vec3 L = normalize(posFocus - vertSCA.xyz);
    vec3 V = normalize(obs - vertSCA.xyz);

    vec3 colRes = llumAmbient * matamb;
    float cosAlfa = dot(NSCA, L);
    if (cosAlfa > 0.0) {
        colRes += colFocus * matdiff * cosAlfa;
        if (matshin != 0.0) {
            float cosBeta = dot(reflect(-L, NSCA), V);
            if (cosBeta > 0.0)
                colRes += colFocus * matspec * pow(cosBeta, matshin);
        }
    }
    fcolor = colRes;
    gl_Position = proj * view * vertSCA;
}
