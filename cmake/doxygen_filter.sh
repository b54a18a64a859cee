#!/bin/sh
# Doxygen's input filter: fx9's // comments as Doxygen's /// (not "// clang-format" or "// ----").
exec sed -e 's|^\([[:space:]]*\)// \([^c-]\)|\1/// \2|' "$1"
