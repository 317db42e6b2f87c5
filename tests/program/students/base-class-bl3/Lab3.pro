TEMPLATE = app
QT += opengl widgets
CONFIG += c++14

# BL3GLWidget, Model/ and models/ are the course's (not handed in).
INCLUDEPATH += ./Model
HEADERS += MyForm.h BL3GLWidget.h MyGLWidget.h ./Model/model.h
SOURCES += main.cpp MyForm.cpp BL3GLWidget.cpp MyGLWidget.cpp ./Model/model.cpp
FORMS += MyForm.ui
