#include "MyGLWidget.h"

#include <iostream>

MyGLWidget::MyGLWidget(QWidget *parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
}

MyGLWidget::~MyGLWidget() {
  if (program != nullptr) delete program;
}

void MyGLWidget::initializeGL() {
  initializeOpenGLFunctions();
  glClearColor(0.5, 0.7, 1.0, 1.0);
  glEnable(GL_DEPTH_TEST);
  carregaShaders();
  creaBuffersModel();
  creaBuffersTerraIParet();
  iniEscena();
  iniCamera();
  enviaFocus();
}

void MyGLWidget::iniEscena() {
  centreEsc = glm::vec3(0, 0, 0);
  radiEsc = std::sqrt(2.f * 2.f + 1.f * 1.f + 2.f * 2.f);
}

void MyGLWidget::iniCamera() {
  angleY = 0.0;
  ra = 1.0;
  fov = 2 * std::asin(1.f / 1.5f);
  zn = radiEsc * 2 - radiEsc;
  zf = radiEsc * 2 + radiEsc;
  projectTransform();
  viewTransform();
}

void MyGLWidget::enviaFocus() {
  glUniform3fv(posFocusLoc, 1, &posFocus[0]);
  glUniform3fv(colFocusLoc, 1, &colFocus[0]);
  glUniform3fv(llumAmbientLoc, 1, &llumAmbient[0]);
}

void MyGLWidget::paintGL() {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glBindVertexArray(VAO_Terra);
  modelTransformTerra();
  glDrawArrays(GL_TRIANGLES, 0, 12);

  glBindVertexArray(VAO_Model);
  modelTransformModel();
  glDrawArrays(GL_TRIANGLES, 0, patr.corners());

  glBindVertexArray(0);
}

void MyGLWidget::resizeGL(int w, int h) {
  ra = float(w) / float(h);
  projectTransform();
}

void MyGLWidget::modelTransformModel() {
  glm::mat4 TG(1.f);
  TG = glm::translate(TG, glm::vec3(0, -0.4f, 0));
  glUniformMatrix4fv(transLoc, 1, GL_FALSE, &TG[0][0]);
}

void MyGLWidget::modelTransformTerra() {
  glm::mat4 TG(1.f);
  glUniformMatrix4fv(transLoc, 1, GL_FALSE, &TG[0][0]);
}

void MyGLWidget::projectTransform() {
  glm::mat4 Proj = glm::perspective(fov, ra, zn, zf);
  glUniformMatrix4fv(projLoc, 1, GL_FALSE, &Proj[0][0]);
}

void MyGLWidget::viewTransform() {
  glm::mat4 View(1.f);
  View = glm::translate(View, glm::vec3(0, 0, -2 * radiEsc));
  View = glm::rotate(View, 0.3f, glm::vec3(1, 0, 0));
  View = glm::rotate(View, -angleY, glm::vec3(0, 1, 0));
  View = glm::translate(View, -centreEsc);
  glUniformMatrix4fv(viewLoc, 1, GL_FALSE, &View[0][0]);
}

void MyGLWidget::keyPressEvent(QKeyEvent *event) {
  makeCurrent();
  switch (event->key()) {
    case Qt::Key_K:
      posFocus.x -= 0.5;
      enviaFocus();
      break;
    case Qt::Key_L:
      posFocus.x += 0.5;
      enviaFocus();
      break;
    case Qt::Key_Left:
      angleY -= 0.3;
      viewTransform();
      break;
    case Qt::Key_Right:
      angleY += 0.3;
      viewTransform();
      break;
    default:
      event->ignore();
      break;
  }
  update();
}

void MyGLWidget::creaBuffersModel() {
  patr.load("./models/ninot.obj");
  GLuint VBO[6];
  glGenVertexArrays(1, &VAO_Model);
  glBindVertexArray(VAO_Model);
  glGenBuffers(6, VBO);

  const std::vector<float> *data[6] = {&patr.VBO_vertices(), &patr.VBO_normals(), &patr.VBO_matamb(),
                                        &patr.VBO_matdiff(), &patr.VBO_matspec(), &patr.VBO_matshin()};
  const GLint locs[6] = {vertexLoc, normalLoc, matambLoc, matdiffLoc, matspecLoc, matshinLoc};
  for (int i = 0; i < 6; ++i) {
    glBindBuffer(GL_ARRAY_BUFFER, VBO[i]);
    glBufferData(GL_ARRAY_BUFFER, sizeof(float) * data[i]->size(), data[i]->data(), GL_STATIC_DRAW);
    glVertexAttribPointer(locs[i], i == 5 ? 1 : 3, GL_FLOAT, GL_FALSE, 0, 0);
    glEnableVertexAttribArray(locs[i]);
  }
  glBindVertexArray(0);
}

void MyGLWidget::creaBuffersTerraIParet() {
  // The floor (y = -1) and the wall behind it (z = -2): two quads, 12 corners.
  glm::vec3 posterra[12] = {
      glm::vec3(-2.0, -1.0, 2.0), glm::vec3(2.0, -1.0, 2.0),   glm::vec3(-2.0, -1.0, -2.0),
      glm::vec3(-2.0, -1.0, -2.0), glm::vec3(2.0, -1.0, 2.0),  glm::vec3(2.0, -1.0, -2.0),
      glm::vec3(-2.0, -1.0, -2.0), glm::vec3(2.0, -1.0, -2.0), glm::vec3(-2.0, 1.0, -2.0),
      glm::vec3(-2.0, 1.0, -2.0),  glm::vec3(2.0, -1.0, -2.0), glm::vec3(2.0, 1.0, -2.0)};
  glm::vec3 n1(0, 1, 0), n2(0, 0, 1);
  glm::vec3 normterra[12] = {n1, n1, n1, n1, n1, n1, n2, n2, n2, n2, n2, n2};

  // Blue plastic.
  glm::vec3 amb(0.0, 0.0, 0.2);
  glm::vec3 diff(0.0, 0.0, 0.8);
  glm::vec3 spec(1.0, 1.0, 1.0)
  espec = spec;
  float shin = 100;

  glm::vec3 matambterra[12], matdiffterra[12], matspecterra[12];
  float matshinterra[12];
  for (int i = 0; i < 12; ++i) {
    matambterra[i] = amb;
    matdiffterra[i] = diff;
    matspecterra[i] = spec;
    matshinterra[i] = shin;
  }

  glGenVertexArrays(1, &VAO_Terra);
  glBindVertexArray(VAO_Terra);
  GLuint VBO[6];
  glGenBuffers(6, VBO);
  const void *data[6] = {posterra, normterra, matambterra, matdiffterra, matspecterra, matshinterra};
  const GLsizeiptr sizes[6] = {sizeof posterra, sizeof normterra, sizeof matambterra,
                               sizeof matdiffterra, sizeof matspecterra, sizeof matshinterra};
  const GLint locs[6] = {vertexLoc, normalLoc, matambLoc, matdiffLoc, matspecLoc, matshinLoc};
  for (int i = 0; i < 6; ++i) {
    glBindBuffer(GL_ARRAY_BUFFER, VBO[i]);
    glBufferData(GL_ARRAY_BUFFER, sizes[i], data[i], GL_STATIC_DRAW);
    glVertexAttribPointer(locs[i], i == 5 ? 1 : 3, GL_FLOAT, GL_FALSE, 0, 0);
    glEnableVertexAttribArray(locs[i]);
  }
  glBindVertexArray(0);
}

void MyGLWidget::carregaShaders() {
  QOpenGLShader fs(QOpenGLShader::Fragment, this);
  QOpenGLShader vs(QOpenGLShader::Vertex, this);
  fs.compileSourceFile("shaders/basicLlumShader.frag");
  vs.compileSourceFile("shaders/basicLlumShader.vert");
  program = new QOpenGLShaderProgram(this);
  program->addShader(&fs);
  program->addShader(&vs);
  program->link();
  program->bind();

  vertexLoc = glGetAttribLocation(program->programId(), "vertex");
  normalLoc = glGetAttribLocation(program->programId(), "normal");
  matambLoc = glGetAttribLocation(program->programId(), "matamb");
  matdiffLoc = glGetAttribLocation(program->programId(), "matdiff");
  matspecLoc = glGetAttribLocation(program->programId(), "matspec");
  matshinLoc = glGetAttribLocation(program->programId(), "matshin");

  transLoc = glGetUniformLocation(program->programId(), "TG");
  projLoc = glGetUniformLocation(program->programId(), "proj");
  viewLoc = glGetUniformLocation(program->programId(), "view");
  posFocusLoc = glGetUniformLocation(program->programId(), "posFocus");
  colFocusLoc = glGetUniformLocation(program->programId(), "colFocus");
  llumAmbientLoc = glGetUniformLocation(program->programId(), "llumAmbient");
}
