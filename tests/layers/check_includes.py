#!/usr/bin/env python3
"""The include directions of render/ (docs/halo-pipeline.md, "Code layout"), read from the sources.

  check_includes.py ROOT             fails naming each file and line of render/core that includes
                                     a GL, DICOM or other file-format header, an io or gl header
                                     of ours, or Qt; and each of widgets/ that includes one of
                                     ours from outside the core, or GL.
  check_includes.py ROOT --control   the same rules over render/io and render/gl, which must
                                     break them (io reads DICOM, gl includes glad): fails when
                                     either is found clean, so the rules are known to see.
"""
import re
import sys
from pathlib import Path

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
# Libraries the core must not reach: GL and its loaders and contexts, the DICOM and other file
# format codecs (they belong to io), video, and Qt (render/ never includes Qt).
FOREIGN = re.compile(r'^(glad/|GL/|GLES|EGL/|KHR/|OSMesa|dcmtk/|gdcm|tinyxml2|lcms2|tiff|zlib|'
                     r'libav|libsw|OpenImageIO/imageio\.h|Q[A-Z]|Qt)')
WIDGET_FOREIGN = re.compile(r'^(glad/|GL/|GLES|EGL/|KHR/|OSMesa|dcmtk/|gdcm|QOpenGL|QtOpenGL)')


def sources(tree):
    return sorted(p for p in tree.rglob('*') if p.suffix in ('.h', '.hpp', '.cpp', '.c'))


def violations(root, tree, foreign, own_dirs):
    """(file, line, include) for each include of `tree` that is foreign or resolves outside
    own_dirs (the quoted includes of ours must be found in the tree's own folders)."""
    found = []
    for f in sources(tree):
        for n, line in enumerate(f.read_text(errors='replace').splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            kind, name = m.groups()
            if kind == '<':
                if foreign.match(name):
                    found.append((f.relative_to(root), n, name))
                continue
            if any((d / name).is_file() for d in [f.parent] + own_dirs):
                continue
            found.append((f.relative_to(root), n, name))
    return found


def main():
    root = Path(sys.argv[1]).resolve()
    control = '--control' in sys.argv[2:]
    core = root / 'render' / 'core'
    core_dirs = [core / 'include', core / 'src']
    if not core.is_dir():
        print(f'{core}: missing (render/ is split into core, io and gl)')
        return 1
    if control:
        status = 0
        for part in ('io', 'gl'):
            tree = root / 'render' / part
            found = violations(root, tree, FOREIGN, core_dirs)
            print(f'{tree}: {len(found)} includes the core may not have (some expected)')
            if not found:
                print(f'{tree}: none found; the rules see nothing')
                status = 1
        return status
    found = violations(root, core, FOREIGN, core_dirs)
    # The widgets may include Qt and their own headers; of ours only the core's.
    widgets = root / 'widgets'
    if widgets.is_dir():
        found += [v for v in violations(root, widgets, WIDGET_FOREIGN, core_dirs + [widgets])]
    for f, n, name in found:
        print(f'{f}:{n}: includes {name}, which is not the core\'s')
    print(f'{len(found)} wrong-way includes in render/core and widgets/')
    return 1 if found else 0


if __name__ == '__main__':
    sys.exit(main())
