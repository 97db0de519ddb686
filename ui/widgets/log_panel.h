#pragma once
// The console's log (issue 7: bad input gets "a clear message in the window and the log"): time-stamped
// lines, errors in red; every line also goes to stderr through qInfo / qWarning.
//   log->append(tr("Cannot open video.avi"), /*error=*/true);

#include <QWidget>

class QPlainTextEdit;

namespace ers::ui {

class LogPanel : public QWidget {
    Q_OBJECT
  public:
    explicit LogPanel(QWidget* parent = nullptr);
    void append(const QString& text, bool error);
    QString lastError() const { return last_error_; }
    QString text() const;

  private:
    QPlainTextEdit* view_ = nullptr;
    QString last_error_;
};

}  // namespace ers::ui
