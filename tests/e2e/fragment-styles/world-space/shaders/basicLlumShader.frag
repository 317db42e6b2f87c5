#version 330 core
in vec3 vObj;
in vec3 nObj;
in vec3 ka;
in vec3 kd;
in vec3 ks;
in float shin;
uniform mat4 view;
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;
out vec4 FragColor;
void main()
{
    // lit in world space: the eye from the inverse of view
    vec3 eye = (inverse(view) * vec4(0.0, 0.0, 0.0, 1.0)).xyz;
    vec3 N = normalize(nObj);
    vec3 L = normalize(posFocus - vObj);
    vec3 c = llumAmbient * ka;
    float d = dot(N, L);
    if (d > 0.0) {
        c += colFocus * kd * d;
        vec3 R = reflect(-L, N);
        float rv = dot(R, normalize(eye - vObj));
        if (rv > 0.0 && shin > 0.0) c += ks * colFocus * pow(rv, shin);
    }
    FragColor = vec4(c, 1.0);
}
