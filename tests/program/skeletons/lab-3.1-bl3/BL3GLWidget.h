// Course support code (written for the shader-grader's samples): the newer years' base class. It draws the
// scene (a model standing on a floor in front of a wall), loads shaders/basicLlumShader.{vert,frag} and moves
// the camera with the arrow keys; a student's MyGLWidget derives from it and overrides what the lab asks.
#ifndef BL3GLWIDGET_H
#define BL3GLWIDGET_H

#include <QKeyEvent>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShader>
#include <QOpenGLShaderProgram>
#include <QOpenGLWidget>

#define GLM_FORCE_RADIANS
#include "glm/glm.hpp"
#include "glm/gtc/matrix_transform.hpp"
#include "model.h"

class BL3GLWidget : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
  Q_OBJECT

 public:
  BL3GLWidget(QWidget *parent = 0);
  virtual ~BL3GLWidget();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int width, int height) override;
  /// Left and Right turn the camera around the scene; other keys are ignored.
  void keyPressEvent(QKeyEvent *event) override;

  /// The floor and wall's material, into matAmbTerra ... matShinTerra (the course's default: matte purple).
  virtual void iniMaterialTerra();
  virtual void carregaShaders();
  virtual void viewTransform();
  virtual void projectTransform();
  virtual void modelTransformModel();
  virtual void modelTransformTerra();

  void creaBuffersModel();
  void creaBuffersTerraIParet();
  void iniEscena();
  void iniCamera();

  GLuint VAO_Model = 0, VAO_Terra = 0;
  GLint transLoc = -1, projLoc = -1, viewLoc = -1;
  GLint vertexLoc = -1, normalLoc = -1, matambLoc = -1, matdiffLoc = -1, matspecLoc = -1, matshinLoc = -1;
  QOpenGLShaderProgram *program = nullptr;

  glm::vec3 matAmbTerra, matDiffTerra, matSpecTerra;
  float matShinTerra = 0;

  Model patr;
  glm::vec3 centreEsc;
  float radiEsc = 1, fov = 1, ra = 1, zn = 1, zf = 10;
  float angleY = 0;
  glm::mat4 View = glm::mat4(1.f);
};

#endif
