TEMPLATE = app
QT += opengl widgets
CONFIG += c++14

INCLUDEPATH += ./Model
HEADERS += MyForm.h MyGLWidget.h ./Model/model.h
SOURCES += main.cpp MyForm.cpp MyGLWidget.cpp ./Model/model.cpp
FORMS += MyForm.ui
