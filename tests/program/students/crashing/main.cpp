#include <QApplication>
#include <QSurfaceFormat>

#include "MyForm.h"

int main(int argc, char **argv) {
  QSurfaceFormat f;
  f.setVersion(3, 3);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(f);
  QApplication a(argc, argv);
  MyForm form;
  form.show();
  return a.exec();
}
