#include "Finestra.h"

#include <QStatusBar>

#include "MyGLWidget.h"

Finestra::Finestra(QWidget *parent) : QMainWindow(parent) {
  glWidget = new MyGLWidget(this);
  setCentralWidget(glWidget);
  statusBar()->showMessage("K / L: move the light, arrows: turn the camera");
  setWindowTitle("IDI - Il·luminació");
  resize(700, 600);
}
