#include "halo/FigureSvg.h"

#include "halo/Callouts.h"
#include "halo/Error.h"

#include "ImageFiles.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

namespace halo {

namespace {

std::string base64(const std::string& in) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((in.size() + 2) / 3 * 4 + in.size() / 57 + 1);
    for (std::size_t i = 0; i < in.size(); i += 3) {
        const unsigned b0 = static_cast<unsigned char>(in[i]);
        const unsigned b1 = i + 1 < in.size() ? static_cast<unsigned char>(in[i + 1]) : 0;
        const unsigned b2 = i + 2 < in.size() ? static_cast<unsigned char>(in[i + 2]) : 0;
        const unsigned v = (b0 << 16) | (b1 << 8) | b2;
        out += k[(v >> 18) & 63];
        out += k[(v >> 12) & 63];
        out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
        out += i + 2 < in.size() ? k[v & 63] : '=';
        if ((i / 3 + 1) % 19 == 0) out += '\n';  // 76 characters a line
    }
    return out;
}

// A coordinate: enough digits for a hundredth of a pixel.
std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", v);
    std::string s = b;
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

std::string colour(const glm::dvec4& c) {
    auto byte = [](double v) { return std::to_string(int(std::lround(std::clamp(v, 0.0, 1.0) * 255))); };
    std::string s = "rgb(" + byte(c.r) + "," + byte(c.g) + "," + byte(c.b) + ")";
    return s;
}

std::string textElement(const PlacedText& t, const AnnotationLayout& L, const std::string& indent) {
    std::string s = indent + "<text x=\"" + num(t.pos.x) + "\" y=\"" + num(t.pos.y) +
                    "\" font-family=\"DejaVu Sans\" font-size=\"" + num(t.sizePx) + "\"";
    if (t.bold) s += " font-weight=\"bold\"";
    s += " fill=\"" + colour(L.ink) + "\"";
    if (L.ink.a < 1) s += " fill-opacity=\"" + num(L.ink.a) + "\"";
    return s + " xml:space=\"preserve\">" + xmlEscape(t.text) + "</text>\n";
}

} // namespace

std::string xmlEscape(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        case '\'': o += "&apos;"; break;
        default: o += c;
        }
    }
    return o;
}

std::string figureSvg(const std::string& png, const AnnotationLayout& L) {
    std::ostringstream o;
    const std::string W = std::to_string(L.width), H = std::to_string(L.height);
    const std::string stroke = "stroke=\"" + colour(L.ink) + "\"" + (L.ink.a < 1 ? " stroke-opacity=\"" + num(L.ink.a) + "\"" : "");
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\" width=\"" << W
      << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H << "\">\n"
      << "  <!-- Halo Studio figure: the rendering (embedded PNG) and its annotations in its pixels -->\n"
      << "  <image id=\"figure\" x=\"0\" y=\"0\" width=\"" << W << "\" height=\"" << H
      << "\" preserveAspectRatio=\"none\" xlink:href=\"data:image/png;base64,\n" << base64(png) << "\"/>\n"
      << "  <g id=\"annotations\">\n";
    int i = 0;
    for (const PlacedCallout& c : L.callouts) {
        o << "    <g id=\"callout-" << ++i << "\" class=\"callout\">\n";
        if (!c.leader.empty()) {
            std::string d;
            for (std::size_t k = 0; k < c.leader.size(); ++k) d += (k ? " L " : "M ") + num(c.leader[k].x) + " " + num(c.leader[k].y);
            o << "      <path d=\"" << d << "\" fill=\"none\" " << stroke << " stroke-width=\"" << num(L.lineWidth)
              << "\" stroke-linecap=\"butt\"/>\n";
        }
        o << "      <circle cx=\"" << num(c.anchorPx.x) << "\" cy=\"" << num(c.anchorPx.y) << "\" r=\""
          << num(calloutDotRadius(L)) << "\" fill=\"" << colour(L.ink) << "\"/>\n"
          << textElement(c.label, L, "      ") << "    </g>\n";
    }
    if (L.scaleBar) {
        o << "    <g id=\"scale-bar\">\n      <rect x=\"" << num(L.barLo.x) << "\" y=\"" << num(L.barLo.y) << "\" width=\""
          << num(L.barHi.x - L.barLo.x) << "\" height=\"" << num(L.barHi.y - L.barLo.y) << "\" fill=\"" << colour(L.ink) << "\"/>\n"
          << textElement(L.barLabel, L, "      ") << "    </g>\n";
    }
    if (!L.letters.empty()) {
        o << "    <g id=\"orientation\">\n";
        for (const PlacedText& t : L.letters) o << textElement(t, L, "      ");
        o << "    </g>\n";
    }
    o << "  </g>\n</svg>\n";
    return o.str();
}

void writeFigureSvg(const std::string& path, const Image& figure, const AnnotationLayout& layout,
                    const ImageWriteOptions& options) {
    const std::filesystem::path tmpPng = detail::temporaryImagePath(path + ".png");
    const std::filesystem::path tmp = detail::temporaryImagePath(path);
    std::string png;
    try {
        ImageWriteOptions rgb = options;
        rgb.cmykProfile.clear();  // the SVG's figure is RGB whatever the raster's separation
        writeImage(tmpPng.string(), figure, rgb);
        std::ifstream in(tmpPng, std::ios::binary);
        png.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        if (!in.good() && !in.eof()) throw InputError(path + ": cannot read back the figure's PNG");
        detail::removeQuietly(tmpPng);
        std::ofstream out(tmp, std::ios::binary);
        out << figureSvg(png, layout);
        out.close();
        if (!out) throw InputError(path + ": cannot write the SVG");
        detail::moveIntoPlace(tmp, path);
    } catch (...) {
        detail::removeQuietly(tmpPng);
        detail::removeQuietly(tmp);
        throw;
    }
}

} // namespace halo
