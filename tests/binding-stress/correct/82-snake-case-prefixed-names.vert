#version 330 core

in vec3 a_position;
in vec3 a_normal;
in vec3 a_ambient;
in vec3 a_diffuse;
in vec3 a_specular;
in float a_shininess;

uniform mat4 u_projection;
uniform mat4 u_view;
uniform mat4 u_model;
uniform vec3 u_light_position;   // world space
uniform vec3 u_light_color;
uniform vec3 u_ambient_light;

out vec3 v_color;

void main()
{
    mat4 model_view = u_view * u_model;
    vec4 eye_position = model_view * vec4(a_position, 1.0);
    vec3 eye_normal = normalize(inverse(transpose(mat3(model_view))) * a_normal);
    vec3 eye_light = (u_view * vec4(u_light_position, 1.0)).xyz;
    vec3 to_light = normalize(eye_light - eye_position.xyz);
    vec3 to_eye = normalize(-eye_position.xyz);

    float n_dot_l = dot(eye_normal, to_light);
    vec3 color = u_ambient_light * a_ambient;
    if (n_dot_l > 0.0)
        color += u_light_color * a_diffuse * n_dot_l;
    if (n_dot_l >= 0.0 && a_shininess > 0.0) {
        float r_dot_v = dot(reflect(-to_light, eye_normal), to_eye);
        if (r_dot_v > 0.0)
            color += u_light_color * a_specular * pow(r_dot_v, a_shininess);
    }
    v_color = color;
    gl_Position = u_projection * eye_position;
}
