#include "log_panel.h"

#include <QDateTime>
#include <QPlainTextEdit>
#include <QVBoxLayout>
#include <QtGlobal>

namespace ers::ui {

LogPanel::LogPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("LogPanel");
    view_ = new QPlainTextEdit(this);
    view_->setReadOnly(true);
    view_->setMaximumBlockCount(2000);
    view_->setFont(QFont("monospace"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(view_);
}

void LogPanel::append(const QString& text, bool error) {
    const QString stamp = QDateTime::currentDateTime().toString("HH:mm:ss.zzz");
    const QString html = QStringLiteral("<span style='color:%1'>%2 %3</span>")
                             .arg(error ? "#d32f2f" : "palette(text)", stamp, text.toHtmlEscaped());
    view_->appendHtml(html);
    if (error) {
        last_error_ = text;
        qWarning("%s", qPrintable(text));
    } else {
        qInfo("%s", qPrintable(text));
    }
}

QString LogPanel::text() const {
    return view_->toPlainText();
}

}  // namespace ers::ui
