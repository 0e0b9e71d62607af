#pragma once
// Small settings the main window's files share: the folder each kind of file dialog opened last.
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QString>

namespace studio {

// The folder a file dialog of one kind ("open", "scene", "figure", "preset") opened last; the
// home folder before the first use.
inline QString lastFolder(const char* kind) {
    const QString d = QSettings().value(QString("lastDir/") + kind).toString();
    return !d.isEmpty() && QFileInfo(d).isDir() ? d : QDir::homePath();
}
inline void rememberFolder(const char* kind, const QString& fileOrDir) {
    const QFileInfo fi(fileOrDir);
    QSettings().setValue(QString("lastDir/") + kind, fi.isDir() ? fi.absoluteFilePath() : fi.absolutePath());
}

} // namespace studio
