#include "about_dialog.h"

#include "zermelo/base/library_versions.hpp"

#include <QApplication>
#include <QCoreApplication>
#include <QIcon>
#include <QMessageBox>
#include <QStringList>

#include <qcustomplot.h>

namespace zermelo::ui {

namespace {

struct AboutDialog {
    Q_DECLARE_TR_FUNCTIONS(zermelo::ui::AboutDialog)
};

/// "Qt 6.4.2, QCustomPlot 2.1.0, …" as an HTML list: names and numbers need no translation.
QString libraryList()
{
    QStringList items{QStringLiteral("Qt %1").arg(QLatin1String(qVersion())),
                      QStringLiteral("QCustomPlot %1").arg(QLatin1String(QCUSTOMPLOT_VERSION_STR))};
    for (const LibraryVersion& l : coreLibraryVersions()) {
        QString item = QStringLiteral("%1 %2").arg(QString::fromStdString(l.name), QString::fromStdString(l.version));
        if (l.name == "Boost")
            item += QStringLiteral(" (Odeint, Math)");
        items << item;
    }
    return QStringLiteral("<ul><li>%1</li></ul>").arg(items.join(QStringLiteral("</li><li>")));
}

} // namespace

QString aboutText()
{
    return QStringLiteral("<h3>Zermelo Navigator</h3><p>%1</p><p>%2</p><p>%3</p><p>%4</p><p>%5</p>%6<p>%7</p>")
        .arg(AboutDialog::tr("Version %1").arg(QLatin1String(ZERMELO_VERSION)),
             AboutDialog::tr("Time-optimal navigation of an airship in a wind field, steady or changing with time (Zermelo's problem)."),
             AboutDialog::tr("Drag A and B, change the wind and the airspeed, and compare the optimal path with the "
                             "naive strategies."),
             AboutDialog::tr("It grew out of the student paper %1 by O.&nbsp;Kureš, M.&nbsp;Mikloš and "
                             "L.&nbsp;Trnka.")
                 .arg(QStringLiteral("<i>Navigace vzducholodi</i>")),
             AboutDialog::tr("Built with:"), libraryList(),
             AboutDialog::tr("Copyright © 2026 the Zermelo Navigator authors. Free software under the MIT licence."));
}

QMessageBox* createAboutBox(QWidget* parent)
{
    auto* box = new QMessageBox(parent);
    box->setObjectName(QStringLiteral("aboutBox"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowTitle(AboutDialog::tr("About Zermelo Navigator"));
    box->setTextFormat(Qt::RichText);
    box->setText(aboutText());
    box->setStandardButtons(QMessageBox::Ok);
    // As QMessageBox::about: the application's icon.
    const QIcon icon = QApplication::windowIcon();
    if (!icon.isNull())
        box->setIconPixmap(icon.pixmap(64, 64));
    return box;
}

void showAboutBox(QWidget* parent)
{
    QMessageBox* box = createAboutBox(parent);
    box->setWindowModality(Qt::WindowModal);
    box->open();
}

} // namespace zermelo::ui
