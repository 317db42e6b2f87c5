#version 330 core
in vec3 vObj;
in vec3 nObj;
in vec3 ka;
in vec3 kd;
in vec3 ks;
in float shin;
uniform mat4 view;
uniform mat4 TG;
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;
out vec4 FragColor;
void main()
{
    // everything brought to eye space here
    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));
    vec3 N = normalize(NormalMatrix * nObj);
    vec3 P = (view * TG * vec4(vObj, 1.0)).xyz;
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - P);
    vec3 c = llumAmbient * ka;
    float d = dot(N, L);
    if (d > 0.0) {
        c += colFocus * kd * d;
        vec3 R = reflect(-L, N);
        float rv = dot(R, normalize(-P));
        if (rv > 0.0 && shin > 0.0) c += ks * colFocus * pow(rv, shin);
    }
    FragColor = vec4(c, 1.0);
}
