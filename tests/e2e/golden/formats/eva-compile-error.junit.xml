<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="shader-grader" tests="5" failures="5" errors="0" time="0">
  <testsuite name="submissions-sample/eva-compile-error" tests="5" failures="5" errors="0" skipped="0" time="0" file="submissions-sample/eva-compile-error/Lab3-Illuminacio/shaders/basicLlumShader.vert">
    <properties>
      <property name="verdict" value="compile-error"/>
      <property name="summary" value="the shader does not compile: 4 errors, the first at line 61"/>
      <property name="score" value="0"/>
      <property name="max-score" value="10"/>
      <property name="rubric" value="lab-3.1-phong"/>
      <property name="shader" value="Lab3-Illuminacio/shaders/basicLlumShader.vert"/>
    </properties>
    <testcase classname="shader-grader.lab-3.1-phong" name="compiles: Compiles and links" time="0">
      <failure message="the shader does not compile: 4 errors, the first at line 61" type="compile-error">the shader does not compile: 4 errors, the first at line 61

Lab3-Illuminacio/shaders/basicLlumShader.vert:61: error: '*' : wrong operand types: no operation '*' exists that takes a left-hand operand of type ' temp 4X4 matrix of float' and a right operand of type ' in 3-component vector of float' (or there is no acceptable conversion)
  hint: a mat4 multiplies a vec4: write vec4(v, 1.0) for a point (vec4(v, 0.0) for a direction), or mat3(M) * v for a direction
    61 |     vec3 vertexSCO = view * TG * vertex;
Lab3-Illuminacio/shaders/basicLlumShader.vert:61: error: '=' : cannot convert from ' temp 4X4 matrix of float' to ' temp 3-component vector of float'
    61 |     vec3 vertexSCO = view * TG * vertex;
Lab3-Illuminacio/shaders/basicLlumShader.vert:65: error: 'Phong' : no matching overloaded function found
  hint: no declaration of Phong() takes these arguments: check how many you pass and their types (vec3 or vec4, float or int)
    65 |     fcolor = Phong(NormSCO, L, vertexSCO);
Lab3-Illuminacio/shaders/basicLlumShader.vert:65: error: 'assign' : cannot convert from ' const float' to ' smooth out 3-component vector of float'
    65 |     fcolor = Phong(NormSCO, L, vertexSCO);

at submissions-sample/eva-compile-error/Lab3-Illuminacio/shaders/basicLlumShader.vert:61
</failure>
    </testcase>
    <testcase classname="shader-grader.lab-3.1-phong" name="position: gl_Position = proj * view * TG * vertex" time="0">
      <failure message="the shader does not compile: 4 errors, the first at line 61" type="compile-error">the shader does not compile: 4 errors, the first at line 61

Lab3-Illuminacio/shaders/basicLlumShader.vert:61: error: '*' : wrong operand types: no operation '*' exists that takes a left-hand operand of type ' temp 4X4 matrix of float' and a right operand of type ' in 3-component vector of float' (or there is no acceptable conversion)
  hint: a mat4 multiplies a vec4: write vec4(v, 1.0) for a point (vec4(v, 0.0) for a direction), or mat3(M) * v for a direction
    61 |     vec3 vertexSCO = view * TG * vertex;
Lab3-Illuminacio/shaders/basicLlumShader.vert:61: error: '=' : cannot convert from ' temp 4X4 matrix of float' to ' temp 3-component vector of float'
    61 |     vec3 vertexSCO = view * TG * vertex;
Lab3-Illuminacio/shaders/basicLlumShader.vert:65: error: 'Phong' : no matching overloaded function found
  hint: no declaration of Phong() takes these arguments: check how many you pass and their types (vec3 or vec4, float or int)
    65 |     fcolor = Phong(NormSCO, L, vertexSCO);
Lab3-Illuminacio/shaders/basicLlumShader.vert:65: error: 'assign' : cannot convert from ' const float' to ' smooth out 3-component vector of float'
    65 |     fcolor = Phong(NormSCO, L, vertexSCO);

at submissions-sample/eva-compile-error/Lab3-Illuminacio/shaders/basicLlumShader.vert:61
</failure>
    </testcase>
    <testcase classname="shader-grader.lab-3.1-phong" name="ambient-diffuse: Ambient and diffuse terms (Lambert)" time="0">
      <failure message="the shader does not compile: 4 errors, the first at line 61" type="compile-error">the shader does not compile: 4 errors, the first at line 61

Lab3-Illuminacio/shaders/basicLlumShader.vert:61: error: '*' : wrong operand types: no operation '*' exists that takes a left-hand operand of type ' temp 4X4 matrix of float' and a right operand of type ' in 3-component vector of float' (or there is no acceptable conversion)
  hint: a mat4 multiplies a vec4: write vec4(v, 1.0) for a point (vec4(v, 0.0) for a direction), or mat3(M) * v for a direction
    61 |     vec3 vertexSCO = view * TG * vertex;
Lab3-Illuminacio/shaders/basicLlumShader.vert:61: error: '=' : cannot convert from ' temp 4X4 matrix of float' to ' temp 3-component vector of float'
    61 |     vec3 vertexSCO = view * TG * vertex;
Lab3-Illuminacio/shaders/basicLlumShader.vert:65: error: 'Phong' : no matching overloaded function found
  hint: no declaration of Phong() takes these arguments: check how many you pass and their types (vec3 or vec4, float or int)
    65 |     fcolor = Phong(NormSCO, L, vertexSCO);
Lab3-Illuminacio/shaders/basicLlumShader.vert:65: error: 'assign' : cannot convert from ' const float' to ' smooth out 3-component vector of float'
    65 |     fcolor = Phong(NormSCO, L, vertexSCO);

at submissions-sample/eva-compile-error/Lab3-Illuminacio/shaders/basicLlumShader.vert:61
</failure>
    </testcase>
    <testcase classname="shader-grader.lab-3.1-phong" name="specular: Specular term (Phong)" time="0">
      <failure message="the shader does not compile: 4 errors, the first at line 61" type="compile-error">the shader does not compile: 4 errors, the first at line 61

Lab3-Illuminacio/shaders/basicLlumShader.vert:61: error: '*' : wrong operand types: no operation '*' exists that takes a left-hand operand of type ' temp 4X4 matrix of float' and a right operand of type ' in 3-component vector of float' (or there is no acceptable conversion)
  hint: a mat4 multiplies a vec4: write vec4(v, 1.0) for a point (vec4(v, 0.0) for a direction), or mat3(M) * v for a direction
    61 |     vec3 vertexSCO = view * TG * vertex;
Lab3-Illuminacio/shaders/basicLlumShader.vert:61: error: '=' : cannot convert from ' temp 4X4 matrix of float' to ' temp 3-component vector of float'
    61 |     vec3 vertexSCO = view * TG * vertex;
Lab3-Illuminacio/shaders/basicLlumShader.vert:65: error: 'Phong' : no matching overloaded function found
  hint: no declaration of Phong() takes these arguments: check how many you pass and their types (vec3 or vec4, float or int)
    65 |     fcolor = Phong(NormSCO, L, vertexSCO);
Lab3-Illuminacio/shaders/basicLlumShader.vert:65: error: 'assign' : cannot convert from ' const float' to ' smooth out 3-component vector of float'
    65 |     fcolor = Phong(NormSCO, L, vertexSCO);

at submissions-sample/eva-compile-error/Lab3-Illuminacio/shaders/basicLlumShader.vert:61
</failure>
    </testcase>
    <testcase classname="shader-grader.lab-3.1-phong" name="scene-light: The light belongs to the scene: moving the camera does not change the diffuse shading" time="0">
      <failure message="the shader does not compile: 4 errors, the first at line 61" type="compile-error">the shader does not compile: 4 errors, the first at line 61

Lab3-Illuminacio/shaders/basicLlumShader.vert:61: error: '*' : wrong operand types: no operation '*' exists that takes a left-hand operand of type ' temp 4X4 matrix of float' and a right operand of type ' in 3-component vector of float' (or there is no acceptable conversion)
  hint: a mat4 multiplies a vec4: write vec4(v, 1.0) for a point (vec4(v, 0.0) for a direction), or mat3(M) * v for a direction
    61 |     vec3 vertexSCO = view * TG * vertex;
Lab3-Illuminacio/shaders/basicLlumShader.vert:61: error: '=' : cannot convert from ' temp 4X4 matrix of float' to ' temp 3-component vector of float'
    61 |     vec3 vertexSCO = view * TG * vertex;
Lab3-Illuminacio/shaders/basicLlumShader.vert:65: error: 'Phong' : no matching overloaded function found
  hint: no declaration of Phong() takes these arguments: check how many you pass and their types (vec3 or vec4, float or int)
    65 |     fcolor = Phong(NormSCO, L, vertexSCO);
Lab3-Illuminacio/shaders/basicLlumShader.vert:65: error: 'assign' : cannot convert from ' const float' to ' smooth out 3-component vector of float'
    65 |     fcolor = Phong(NormSCO, L, vertexSCO);

at submissions-sample/eva-compile-error/Lab3-Illuminacio/shaders/basicLlumShader.vert:61
</failure>
    </testcase>
  </testsuite>
</testsuites>
