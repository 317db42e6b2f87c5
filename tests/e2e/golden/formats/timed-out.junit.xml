<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="shader-grader" tests="5" failures="0" errors="5" time="0">
  <testsuite name="hang.vert" tests="5" failures="0" errors="5" skipped="0" time="0" file="hang.vert">
    <properties>
      <property name="verdict" value="timed-out"/>
      <property name="summary" value="your shader used more than 2 s of processor time while the GL ran it: look for loops that run very long, huge local arrays or macros that expand without end"/>
      <property name="score" value="0"/>
      <property name="max-score" value="10"/>
      <property name="rubric" value="lab-3.1-phong"/>
      <property name="shader" value="hang.vert"/>
    </properties>
    <testcase classname="shader-grader.lab-3.1-phong" name="compiles: Compiles and links" time="0">
      <error message="your shader used more than 2 s of processor time while the GL ran it: look for loops that run very long, huge local arrays or macros that expand without end" type="timed-out">your shader used more than 2 s of processor time while the GL ran it: look for loops that run very long, huge local arrays or macros that expand without end
</error>
    </testcase>
    <testcase classname="shader-grader.lab-3.1-phong" name="position: gl_Position = proj * view * TG * vertex" time="0">
      <error message="your shader used more than 2 s of processor time while the GL ran it: look for loops that run very long, huge local arrays or macros that expand without end" type="timed-out">your shader used more than 2 s of processor time while the GL ran it: look for loops that run very long, huge local arrays or macros that expand without end
</error>
    </testcase>
    <testcase classname="shader-grader.lab-3.1-phong" name="ambient-diffuse: Ambient and diffuse terms (Lambert)" time="0">
      <error message="your shader used more than 2 s of processor time while the GL ran it: look for loops that run very long, huge local arrays or macros that expand without end" type="timed-out">your shader used more than 2 s of processor time while the GL ran it: look for loops that run very long, huge local arrays or macros that expand without end
</error>
    </testcase>
    <testcase classname="shader-grader.lab-3.1-phong" name="specular: Specular term (Phong)" time="0">
      <error message="your shader used more than 2 s of processor time while the GL ran it: look for loops that run very long, huge local arrays or macros that expand without end" type="timed-out">your shader used more than 2 s of processor time while the GL ran it: look for loops that run very long, huge local arrays or macros that expand without end
</error>
    </testcase>
    <testcase classname="shader-grader.lab-3.1-phong" name="scene-light: The light belongs to the scene: moving the camera does not change the diffuse shading" time="0">
      <error message="your shader used more than 2 s of processor time while the GL ran it: look for loops that run very long, huge local arrays or macros that expand without end" type="timed-out">your shader used more than 2 s of processor time while the GL ran it: look for loops that run very long, huge local arrays or macros that expand without end
</error>
    </testcase>
  </testsuite>
</testsuites>
