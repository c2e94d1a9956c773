#include "expression_edit.h"

#include <QAbstractTextDocumentLayout>
#include <QCoreApplication>
#include <QFontDatabase>
#include <QKeyEvent>
#include <QLocale>
#include <QMimeData>
#include <QRegularExpression>
#include <QSignalBlocker>
#include <QStringList>
#include <QTextBlock>
#include <QTextCharFormat>

#include <algorithm>
#include <cmath>

namespace zermelo::ui {

ExpressionEdit::ExpressionEdit(QWidget* parent)
    : QPlainTextEdit(parent)
{
    setTabChangesFocus(true);
    setLineWrapMode(QPlainTextEdit::WidgetWidth);
    setWordWrapMode(QTextOption::WrapAnywhere);
    setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    mono.setPointSizeF(font().pointSizeF());
    setFont(mono);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    connect(document()->documentLayout(), &QAbstractTextDocumentLayout::documentSizeChanged, this,
            [this] { updateGeometry(); });
}

QSize ExpressionEdit::sizeHint() const
{
    // As tall as the wrapped text, between one and kMaxLines lines (then it scrolls).
    const int lines = std::clamp(document()->lineCount(), 1, kMaxLines);
    const int margins = 2 * (frameWidth() + static_cast<int>(std::ceil(document()->documentMargin())));
    return {QPlainTextEdit::sizeHint().width(), fontMetrics().lineSpacing() * lines + margins + 2};
}

QSize ExpressionEdit::minimumSizeHint() const { return {80, sizeHint().height()}; }

void ExpressionEdit::setTextSilently(const QString& text)
{
    if (text == toPlainText())
        return;
    const QSignalBlocker block(this);
    setPlainText(text);
    moveCursor(QTextCursor::End);
    setErrorPosition(-1);
}

void ExpressionEdit::setErrorPosition(int position)
{
    m_errorPosition = position;
    QList<QTextEdit::ExtraSelection> marks;
    const QString t = toPlainText();
    if (position >= 0 && !t.isEmpty()) {
        int from = std::min(utf16Index(t, position), static_cast<int>(t.size()) - 1);
        if (from > 0 && t[from].isLowSurrogate())
            --from;
        const int length = t[from].isHighSurrogate() && from + 1 < t.size() ? 2 : 1;
        QTextEdit::ExtraSelection mark;
        mark.cursor = QTextCursor(document());
        mark.cursor.setPosition(from);
        mark.cursor.setPosition(from + length, QTextCursor::KeepAnchor);
        mark.format.setBackground(QColor(255, 205, 205));
        mark.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
        mark.format.setUnderlineColor(QColor(190, 0, 0));
        marks.append(mark);
    }
    setExtraSelections(marks);
}

void ExpressionEdit::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) {
        focusNextChild();
        return;
    }
    QPlainTextEdit::keyPressEvent(event);
}

void ExpressionEdit::insertFromMimeData(const QMimeData* source)
{
    // Plain text only, on one logical line.
    if (!source->hasText())
        return;
    QString text = source->text();
    text.replace(QRegularExpression(QStringLiteral("[\\r\\n\\t]+")), QStringLiteral(" "));
    insertPlainText(text);
}

int utf16Index(const QString& text, int codePoint)
{
    int index = 0;
    for (int k = 0; k < codePoint && index < text.size(); ++k)
        index += text[index].isHighSurrogate() && index + 1 < text.size() ? 2 : 1;
    return index;
}

ParameterText parseParameterText(const QString& text)
{
    ParameterText out;
    static const QRegularExpression name(QStringLiteral("^[A-Za-z_][A-Za-z0-9_]*$"));
    const auto fail = [&out](int position, const QString& message) {
        out.parameters.clear();
        out.errorPosition = position;
        out.error = message;
        return out;
    };
    int start = 0;
    while (start <= text.size()) {
        int end = start;
        while (end < text.size() && text[end] != u',' && text[end] != u';' && text[end] != u'\n')
            ++end;
        const QString item = text.mid(start, end - start);
        int lead = 0;
        while (lead < item.size() && item[lead].isSpace())
            ++lead;
        if (!item.trimmed().isEmpty()) {
            const int eq = static_cast<int>(item.indexOf(u'='));
            if (eq < 0)
                return fail(start + lead, QCoreApplication::translate("ParameterText", "expected name = value"));
            const QString key = item.left(eq).trimmed();
            const QString value = item.mid(eq + 1).trimmed();
            if (key.isEmpty() || !name.match(key).hasMatch())
                return fail(start + lead, QCoreApplication::translate("ParameterText",
                                                                      "a name is a letter or _ followed by letters, digits or _"));
            bool ok = false;
            const double v = QLocale::c().toDouble(value, &ok);
            int valueAt = eq + 1;
            while (valueAt < item.size() && item[valueAt].isSpace())
                ++valueAt;
            valueAt += start;
            if (!ok)
                return fail(valueAt,
                            QCoreApplication::translate("ParameterText", "the value of %1 is not a number").arg(key));
            if (out.parameters.contains(key.toStdString()))
                return fail(start + lead, QCoreApplication::translate("ParameterText", "%1 is given twice").arg(key));
            out.parameters[key.toStdString()] = v;
        }
        start = end + 1;
    }
    return out;
}

QString formatParameterText(const ParameterMap& parameters)
{
    QStringList parts;
    for (const auto& [key, value] : parameters)
        parts << QStringLiteral("%1 = %2").arg(QString::fromStdString(key), QString::number(value, 'g', QLocale::FloatingPointShortest));
    return parts.join(QStringLiteral(", "));
}

} // namespace zermelo::ui
