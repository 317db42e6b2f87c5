#include <QApplication>
#include <QSurfaceFormat>

#include "MyGLWidget.h"

// No form: the GL widget is the window.
int main(int argc, char **argv) {
  QApplication a(argc, argv);
  QSurfaceFormat f;
  f.setVersion(3, 3);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(f);
  MyGLWidget w;
  w.resize(600, 600);
  w.show();
  return a.exec();
}
