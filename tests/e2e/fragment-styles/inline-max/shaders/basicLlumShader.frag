#version 330 core
in vec4 vertexSCO;
in vec3 normalSCO;
flat in vec3 fmatamb;
flat in vec3 fmatdiff;
flat in vec3 fmatspec;
flat in float fmatshin;
uniform mat4 view;
uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;
out vec4 FragColor;
void main()
{
    vec3 N = normalize(normalSCO);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vertexSCO.xyz);
    vec3 V = normalize(-vertexSCO.xyz);
    vec3 R = reflect(-L, N);
    float d = max(dot(N, L), 0.0);
    vec3 c = llumAmbient * fmatamb + colFocus * fmatdiff * d;
    if (d > 0.0 && fmatshin > 0.0) c += fmatspec * colFocus * pow(max(dot(R, V), 0.0), fmatshin);
    FragColor = vec4(c, 1.0);
}
