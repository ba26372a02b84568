#!/usr/bin/env bash
# The book: docs/ built by mdBook into target/book, mdBook installed with
# cargo where it is missing (a pinned 0.4 release, without its server and
# watcher). The pages link pictures and files of the project as
# ../assets/…, ../tests/snapshots/… (true in the source tree and on a
# forge); the book is built to target/book, so the same links resolve there
# once those folders are mirrored into target/, which this script does.
#
# Usage: tools/book.sh   (then open target/book/index.html)
set -euo pipefail
cd "$(dirname "$0")/.."

mdbook_version="0.4.52"
if ! command -v mdbook >/dev/null || [[ "$(mdbook --version)" != "mdbook v$mdbook_version" ]]; then
    echo "installing mdbook $mdbook_version (cargo install; a few minutes the first time)"
    cargo install mdbook --version "$mdbook_version" --locked --no-default-features --quiet
fi
mdbook build docs
mkdir -p target/tests
for folder in assets tests/snapshots figures; do
    rm -rf "target/$folder"
    cp -r "$folder" "target/$folder"
done
echo "the book: target/book/index.html"
