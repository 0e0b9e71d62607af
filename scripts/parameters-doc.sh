#!/usr/bin/env bash
# Remakes the parameter list in docs/parameters.md from the table (render/core/include/halo/Parameters.h)
# with `halo-render --list-parameters`; Parameters.DocsListMatchesTheTable checks the two agree.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${HALO_RENDER:-build/app/halo-render}
doc=docs/parameters.md
list=$("$exe" --list-parameters)
python3 - "$doc" "$list" <<'PY'
import sys
doc, body = sys.argv[1], sys.argv[2]
text = open(doc, encoding="utf-8").read()
begin = text.index("\n", text.index("<!-- parameters begin")) + 1
end = text.index("<!-- parameters end -->")
open(doc, "w", encoding="utf-8").write(text[:begin] + body + "\n" + text[end:])
PY
