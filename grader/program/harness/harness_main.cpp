// The grader's harness main, compiled into the student's program in place of their main.cpp (Qt 5 only,
// no grader code). It shows the student's form, waits for the GL widget's first frame, then follows the
// script in $GRADER_HARNESS_SCRIPT, one step per ';':
//   grab:NAME     the GL widget's framebuffer to $GRADER_HARNESS_OUT/NAME.png
//   key:NAME      a key press and release (a letter, or Left, Right, Up, Down, PageUp, PageDown, Plus, Minus)
//                 sent to the GL widget, then a wait for the repaint it asks for
// Each step is told to the GL spy (grader_spy_mark, when the spy is loaded) and written to
// $GRADER_HARNESS_OUT/events.jsonl, flushed line by line, so a run cut short says how far it got.
// Exit codes: 0 the script ran to its end; 3 the form has no QOpenGLWidget; 4 no first frame in time.

#include <QApplication>
#include <QImage>
#include <QKeyEvent>
#include <QOpenGLWidget>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <string>
#include <vector>

#include "MyForm.h"

namespace {

using SpyMark = void (*)(const char*);

class Harness : public QObject {
 public:
  Harness(QOpenGLWidget* widget, std::vector<std::string> steps, std::string outFolder)
      : widget_(widget), steps_(std::move(steps)), out_(std::move(outFolder)) {
    mark_ = reinterpret_cast<SpyMark>(dlsym(RTLD_DEFAULT, "grader_spy_mark"));
    events_ = std::fopen((out_ + "/events.jsonl").c_str(), "w");
    connect(widget_, &QOpenGLWidget::frameSwapped, this, [this] { onFrame(); });
    waitTimer_.setSingleShot(true);
    connect(&waitTimer_, &QTimer::timeout, this, [this] { onWaitOver(); });
  }

  void start(int firstFrameMs) {
    event("{\"event\":\"shown\"}");
    waiting_ = Waiting::FirstFrame;
    waitTimer_.start(firstFrameMs);
  }

 private:
  enum class Waiting { Nothing, FirstFrame, Repaint, ForcedRepaint };

  void event(const std::string& line) {
    if (events_ == nullptr) return;
    std::fputs((line + "\n").c_str(), events_);
    std::fflush(events_);
  }

  void mark(const std::string& name) {
    if (mark_ != nullptr) mark_(name.c_str());
  }

  void onFrame() {
    ++frames_;
    if (waiting_ == Waiting::FirstFrame) {
      waitTimer_.stop();
      waiting_ = Waiting::Nothing;
      event("{\"event\":\"first-frame\"}");
      QTimer::singleShot(0, this, [this] { next(); });
    } else if (waiting_ == Waiting::Repaint || waiting_ == Waiting::ForcedRepaint) {
      waitTimer_.stop();
      event(std::string("{\"event\":\"repainted\",\"asked\":") + (waiting_ == Waiting::Repaint ? "true" : "false") + "}");
      waiting_ = Waiting::Nothing;
      QTimer::singleShot(0, this, [this] { next(); });
    }
  }

  void onWaitOver() {
    if (waiting_ == Waiting::FirstFrame) {
      event("{\"event\":\"no-first-frame\"}");
      finish(4);
    } else if (waiting_ == Waiting::Repaint) {
      // The program did not ask for a repaint after the key: one is forced, so what it set is drawn.
      event("{\"event\":\"no-repaint\"}");
      waiting_ = Waiting::ForcedRepaint;
      widget_->update();
      waitTimer_.start(3000);
    } else if (waiting_ == Waiting::ForcedRepaint) {
      event("{\"event\":\"no-frame\"}");
      waiting_ = Waiting::Nothing;
      next();
    }
  }

  static int keyCode(const std::string& name) {
    if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return Qt::Key_A + (name[0] - 'A');
    if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return Qt::Key_A + (name[0] - 'a');
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return Qt::Key_0 + (name[0] - '0');
    if (name == "Left") return Qt::Key_Left;
    if (name == "Right") return Qt::Key_Right;
    if (name == "Up") return Qt::Key_Up;
    if (name == "Down") return Qt::Key_Down;
    if (name == "PageUp") return Qt::Key_PageUp;
    if (name == "PageDown") return Qt::Key_PageDown;
    if (name == "Plus") return Qt::Key_Plus;
    if (name == "Minus") return Qt::Key_Minus;
    return 0;
  }

  void next() {
    if (step_ >= steps_.size()) {
      event("{\"event\":\"done\",\"frames\":" + std::to_string(frames_) + "}");
      mark("done");
      finish(0);
      return;
    }
    const std::string step = steps_[step_++];
    const std::size_t colon = step.find(':');
    const std::string kind = step.substr(0, colon);
    const std::string arg = colon == std::string::npos ? "" : step.substr(colon + 1);
    if (kind == "grab") {
      mark("grab:" + arg);
      const QImage image = widget_->grabFramebuffer();
      const std::string file = out_ + "/" + arg + ".png";
      const bool saved = image.save(QString::fromStdString(file), "PNG");
      event("{\"event\":\"grab\",\"name\":\"" + arg + "\",\"saved\":" + (saved ? "true" : "false") + "}");
      QTimer::singleShot(0, this, [this] { next(); });
    } else if (kind == "key") {
      const int code = keyCode(arg);
      mark("key:" + arg);
      event("{\"event\":\"key\",\"key\":\"" + arg + "\"}");
      const QString text = arg.size() == 1 ? QString::fromStdString(arg).toLower() : QString();
      QKeyEvent press(QEvent::KeyPress, code, Qt::NoModifier, text);
      QKeyEvent release(QEvent::KeyRelease, code, Qt::NoModifier, text);
      QCoreApplication::sendEvent(widget_, &press);
      QCoreApplication::sendEvent(widget_, &release);
      waiting_ = Waiting::Repaint;
      waitTimer_.start(2000);
    } else {
      event("{\"event\":\"bad-step\"}");
      QTimer::singleShot(0, this, [this] { next(); });
    }
  }

  void finish(int code) {
    if (events_ != nullptr) std::fclose(events_);
    events_ = nullptr;
    // Straight out: the student's destructors are not what is graded, and must not hang the run.
    std::fflush(nullptr);
    std::exit(code);
  }

  QOpenGLWidget* widget_;
  std::vector<std::string> steps_;
  std::string out_;
  SpyMark mark_ = nullptr;
  std::FILE* events_ = nullptr;
  QTimer waitTimer_;
  Waiting waiting_ = Waiting::Nothing;
  std::size_t step_ = 0;
  int frames_ = 0;
};

std::vector<std::string> splitSteps(const char* script) {
  std::vector<std::string> steps;
  std::string current;
  for (const char* c = script != nullptr ? script : ""; *c != '\0'; ++c) {
    if (*c == ';') {
      if (!current.empty()) steps.push_back(current);
      current.clear();
    } else {
      current += *c;
    }
  }
  if (!current.empty()) steps.push_back(current);
  return steps;
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(format);
  QApplication app(argc, argv);

  const char* outEnv = std::getenv("GRADER_HARNESS_OUT");
  const std::string out = outEnv != nullptr ? outEnv : ".";
  MyForm form;
  form.resize(512, 512);
  form.show();
  QOpenGLWidget* widget = form.findChild<QOpenGLWidget*>();
  if (widget == nullptr) {
    if (std::FILE* events = std::fopen((out + "/events.jsonl").c_str(), "w")) {
      std::fputs("{\"event\":\"no-gl-widget\"}\n", events);
      std::fclose(events);
    }
    return 3;
  }
  Harness harness(widget, splitSteps(std::getenv("GRADER_HARNESS_SCRIPT")), out);
  harness.start(15000);
  return app.exec();
}
