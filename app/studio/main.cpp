// halo-studio: the desktop application. See docs/studio.md.
#include <QApplication>
#include <QCommandLineParser>

#include <iostream>

#include "MainWindow.h"
#include "halo/Scene.h"

namespace {

bool parseSize(const QString& s, QSize& out) {
    const QStringList p = s.toLower().split('x');
    bool a = false, b = false;
    if (p.size() == 2) out = QSize(p[0].toInt(&a), p[1].toInt(&b));
    return a && b && out.width() > 0 && out.height() > 0;
}

} // namespace

int main(int argc, char** argv) {
    // The renderer runs in a headless context of its own (RenderService); the view only paints
    // its frames, so the widget needs no particular OpenGL version.
    QApplication app(argc, argv);
    QApplication::setOrganizationName("HaloStudio");
    QApplication::setApplicationName("halo-studio");
    QApplication::setApplicationVersion("0.1.0");

    QCommandLineParser cli;
    cli.setApplicationDescription("Halo Studio: figures from CT/MRI volumes with flexible volumetric halos.");
    cli.addHelpOption();
    cli.addVersionOption();
    cli.addPositionalArgument("FILE", "A volume, a scene (.json), a figure carrying a scene, or a halo preset.", "[FILE]");
    const QCommandLineOption screenshot("screenshot", "Save an image of the main window once the first full frame is drawn, then quit.", "FILE");
    const QCommandLineOption dock("dock", "Raise a dock: transfer-function, halos, value-influence, direction, profile, focus, depth-fade, render, history, clipping, labels.", "NAME");
    const QCommandLineOption templ("template", "Apply a built-in template (see the Templates menu) or a preset file at start.", "NAME");
    const QCommandLineOption labels("labels", "Open this label map (on the volume's grid) at start.", "FILE");
    const QCommandLineOption orient("orient", "Where the scan's index axes i, j, k point (e.g. LPI), for a file that stores no orientation (as Set orientation… does).", "CODE");
    const QCommandLineOption demoSize("demo-size", "Size of the built-in demo volume (8 to 1024; default 192).", "N", "192");
    const QCommandLineOption windowSize("window-size", "Window size, e.g. 1400x900.", "WxH");
    const QCommandLineOption halo("halo", "Select this halo (0 to 15, the first is 0) at start.", "INDEX");
    const QCommandLineOption focus("focus-at", "Place the focus at this point of the view (fractions, e.g. 0.5,0.4).", "X,Y");
    const QCommandLineOption focusTool("focus-tool", "Start with the focus tool.");
    const QCommandLineOption resetLayout("reset-layout", "Ignore the saved window layout.");
    const QCommandLineOption noRestore("no-restore", "Do not offer to restore an autosave.");
    const QCommandLineOption exportOut("export", "Export the figure through Export figure's path (PNG, TIFF, EXR, JPEG by extension), then quit.", "OUT");
    const QCommandLineOption exportSize("export-size", "Size of the exported figure (default: the scene's output size).", "WxH");
    const QCommandLineOption exportDpi("export-dpi", "Print resolution written into the exported figure (1 to 10000 dots per inch; default: none).", "DPI");
    const QCommandLineOption autosaveMs("autosave-ms", "Autosave every MS milliseconds while there are unsaved changes (default: every minute).", "MS");
    for (const auto& o : {screenshot, dock, templ, labels, orient, demoSize, windowSize, halo, focus, focusTool, resetLayout, noRestore,
                          exportOut, exportSize, exportDpi, autosaveMs})
        cli.addOption(o);
    cli.process(app);

    studio::StartOptions opt;
    const QStringList pos = cli.positionalArguments();
    if (pos.size() > 1) {
        std::cerr << "halo-studio: give at most one FILE\n";
        return 2;
    }
    if (!pos.isEmpty()) opt.file = pos.first();
    opt.screenshot = cli.value(screenshot);
    opt.dock = cli.value(dock);
    opt.templateName = cli.value(templ);
    opt.labels = cli.value(labels);
    if (cli.isSet(orient)) {
        glm::dmat3 axes;
        opt.orient = cli.value(orient).toUpper();
        if (!halo::parseOrientation(opt.orient.toStdString(), axes)) {
            std::cerr << "halo-studio: --orient: '" << cli.value(orient).toStdString()
                      << "' is not an orientation code (three letters, one of L/R, P/A, S/I each, e.g. LPI)\n";
            return 2;
        }
    }
    bool ok = false;
    opt.demoSize = cli.value(demoSize).toInt(&ok);
    if (!ok || opt.demoSize < 8 || opt.demoSize > 1024) {
        std::cerr << "halo-studio: --demo-size must be 8 to 1024\n";
        return 2;
    }
    if (cli.isSet(windowSize) && !parseSize(cli.value(windowSize), opt.windowSize)) {
        std::cerr << "halo-studio: --window-size expects WxH, e.g. 1400x900\n";
        return 2;
    }
    if (cli.isSet(halo)) opt.halo = cli.value(halo).toInt();
    if (cli.isSet(focus)) {
        const QStringList p = cli.value(focus).split(',');
        bool a = false, b = false;
        if (p.size() == 2) opt.focusClick = QPointF(p[0].toDouble(&a), p[1].toDouble(&b));
        if (!a || !b) {
            std::cerr << "halo-studio: --focus-at expects X,Y fractions, e.g. 0.5,0.4\n";
            return 2;
        }
    }
    if (cli.isSet(autosaveMs)) {
        opt.autosaveMs = cli.value(autosaveMs).toInt(&ok);
        if (!ok || opt.autosaveMs < 1) {
            std::cerr << "halo-studio: --autosave-ms must be a positive number of milliseconds\n";
            return 2;
        }
    }
    opt.focusTool = cli.isSet(focusTool);
    opt.exportPath = cli.value(exportOut);
    if (cli.isSet(exportSize) && !parseSize(cli.value(exportSize), opt.exportSize)) {
        std::cerr << "halo-studio: --export-size expects WxH, e.g. 2048x1536\n";
        return 2;
    }
    if (cli.isSet(exportDpi)) {
        bool okDpi = false;
        opt.exportDpi = cli.value(exportDpi).toDouble(&okDpi);
        if (!okDpi || !(opt.exportDpi >= 1 && opt.exportDpi <= 10000)) {
            std::cerr << "halo-studio: --export-dpi expects dots per inch, 1 to 10000 (got '" << cli.value(exportDpi).toStdString() << "')\n";
            return 2;
        }
        if (opt.exportPath.isEmpty()) {
            std::cerr << "halo-studio: --export-dpi needs --export OUT\n";
            return 2;
        }
    }
    if (cli.isSet(exportSize) && opt.exportPath.isEmpty()) {
        std::cerr << "halo-studio: --export-size needs --export OUT\n";
        return 2;
    }
    if (!opt.exportPath.isEmpty() && !opt.screenshot.isEmpty()) {
        std::cerr << "halo-studio: give --export or --screenshot, not both\n";
        return 2;
    }
    opt.restoreLayout = !cli.isSet(resetLayout) && opt.screenshot.isEmpty() && opt.exportPath.isEmpty();
    if (!opt.exportPath.isEmpty()) opt.quietErrors = true;
    opt.offerRestore = !cli.isSet(noRestore);

    studio::MainWindow w(opt);
    w.show();
    return app.exec();
}
