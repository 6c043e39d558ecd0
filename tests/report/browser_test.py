#!/usr/bin/env python3
"""The report as a reader sees it, in Debian's headless Chromium: reports/index.html loaded, its
DOM as the browser built it (--dump-dom), every internal link resolving (an anchor to an id on
the page, a file beside it), every image a file the browser can draw (a PNG or an SVG, checked by
its signature), and no console message; a screenshot of the first screen and of the first
figure kept in OUT_DIR.  Exit 77 (skipped, with the reason) where no Chromium is installed.

Usage: browser_test.py REPORT_DIR OUT_DIR"""
import html.parser
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import urllib.parse


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids, self.links, self.images = set(), [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "a" and a.get("name"):
            self.ids.add(a["name"])
        if tag == "a" and a.get("href"):
            self.links.append(a["href"])
        if tag == "img" and a.get("src"):
            self.images.append(a["src"])


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return shutil.which(name)
    return None


def run(browser, profile, *args):
    # --no-sandbox: ctest runs as root in CI, where Chromium's sandbox refuses to start.
    # --disable-dev-shm-usage: a container's small /dev/shm would crash the renderer.
    cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run",
           f"--user-data-dir={profile}",
           "--enable-logging=stderr", "--v=0", "--window-size=1280,900", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120, check=False)


def is_image(path):
    head = path.read_bytes()[:512]
    return head.startswith(b"\x89PNG\r\n\x1a\n") or b"<svg" in head


def main():
    report, out = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
    browser = chromium()
    if not browser:
        print("SKIP: no Chromium (apt-get install chromium) to open the report in")
        return 77
    index = report / "index.html"
    if not index.is_file():
        print(f"FAIL: no {index}")
        return 1
    out.mkdir(parents=True, exist_ok=True)
    bad = []
    with tempfile.TemporaryDirectory() as profile:
        r = run(browser, profile, "--dump-dom", index.as_uri())
        if r.returncode != 0 or "<body" not in r.stdout:
            print(f"FAIL: chromium --dump-dom exited {r.returncode}: {r.stderr[-500:]}")
            return 1
        console = [l for l in r.stderr.splitlines() if ":CONSOLE" in l]
        bad += [f"console: {l}" for l in console]
        page = Page()
        page.feed(r.stdout)
        for href in page.links:
            u = urllib.parse.urlparse(href)
            if u.scheme in ("http", "https", "mailto"):
                continue  # outside the report: not this test's to fetch (no network)
            if u.scheme and u.scheme != "file":
                bad.append(f"link {href}: scheme {u.scheme}")
                continue
            if not u.path:
                if u.fragment and u.fragment not in page.ids:
                    bad.append(f"link {href}: no element with that id")
                continue
            target = (report / urllib.parse.unquote(u.path)).resolve()
            if not target.exists():
                bad.append(f"link {href}: {target} does not exist")
        for src in page.images:
            target = (report / urllib.parse.unquote(src)).resolve()
            if not target.is_file():
                bad.append(f"image {src}: {target} does not exist")
            elif not is_image(target):
                bad.append(f"image {src}: not a PNG or an SVG")
        shot = run(browser, profile, f"--screenshot={out / 'first-screen.png'}", index.as_uri())
        if shot.returncode != 0 or not (out / "first-screen.png").is_file():
            bad.append(f"no screenshot of the first screen (exit {shot.returncode})")
        if page.images:
            figure = (report / urllib.parse.unquote(page.images[0])).resolve()
            shot = run(browser, profile, f"--screenshot={out / 'figure.png'}", figure.as_uri())
            if shot.returncode != 0 or not (out / "figure.png").is_file():
                bad.append(f"no screenshot of {figure.name} (exit {shot.returncode})")
    for b in bad:
        print("FAIL:", b)
    if not page.images:
        print("FAIL: the report shows no image")
        return 1
    if not bad:
        print(f"browser: {index} in {os.path.basename(browser)}: {len(page.links)} links and {len(page.images)} images "
              f"resolve, no console message; screenshots in {out}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
