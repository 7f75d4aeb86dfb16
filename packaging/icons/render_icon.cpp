// Renders the SVG application icon to the PNG sizes of the hicolor theme at build time, so the
// package carries bitmaps for desktops that do not draw SVG icons:
//   magcal-render-icon ICON.svg OUT_DIR SIZE...  ->  OUT_DIR/SIZExSIZE/apps/<icon name>.png
#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <cstdio>

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");  // a build machine has no display
  QGuiApplication app(argc, argv);
  const QStringList args = app.arguments();
  if (args.size() < 4) {
    std::fprintf(stderr, "usage: magcal-render-icon ICON.svg OUT_DIR SIZE...\n");
    return 64;
  }
  QSvgRenderer svg(args[1]);
  if (!svg.isValid()) {
    std::fprintf(stderr, "%s: not a valid SVG file\n", qPrintable(args[1]));
    return 2;
  }
  const QString name = QFileInfo(args[1]).completeBaseName() + QStringLiteral(".png");
  for (int i = 3; i < args.size(); ++i) {
    bool ok = false;
    const int size = args[i].toInt(&ok);
    if (!ok || size < 8 || size > 1024) {
      std::fprintf(stderr, "%s: size must be 8..1024\n", qPrintable(args[i]));
      return 64;
    }
    QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    svg.render(&painter);
    painter.end();
    const QString dir = QStringLiteral("%1/%2x%2/apps").arg(args[2]).arg(size);
    if (!QDir().mkpath(dir) || !image.save(dir + QLatin1Char('/') + name)) {
      std::fprintf(stderr, "cannot write %s/%s\n", qPrintable(dir), qPrintable(name));
      return 1;
    }
  }
  return 0;
}
