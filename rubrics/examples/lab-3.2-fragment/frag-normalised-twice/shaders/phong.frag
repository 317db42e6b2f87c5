#version 330 core

in vec3 vertSCO;
in vec3 NormSCO;
in vec3 ka;
in vec3 kd;
in vec3 ks;
in float n;

uniform mat4 view;
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec4 fragColor;

void main()
{
    vec3 N = normalize(NormSCO);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vertSCO);
    vec3 colour = llumAmbient * ka;
    float nl = dot(N, L);
    if (nl > 0.0) {
        colour += colFocus * kd * nl;
        vec3 R = reflect(-L, N);
        vec3 V = normalize(-vertSCO);
        float rv = max(dot(R, V), 0.0);
        if (n > 0.0) colour += ks * colFocus * pow(rv, n);
    }
    fragColor = vec4(colour, 1.0);
}
