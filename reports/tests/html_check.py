#!/usr/bin/python3
"""Opens a report.html in headless Chromium and fails on any console message or any request that
leaves the machine (the report must be self-contained). Writes a screenshot of the page.
Usage: html_check.py REPORT.html SCREENSHOT.png"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

# Quiet the browser's own traffic, so that any network request left is the page's.
QUIET = ["--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--no-first-run", "--disable-default-apps", "--disable-extensions", "--no-pings",
         "--disable-domain-reliability", "--disable-client-side-phishing-detection",
         "--disable-features=Translate,OptimizationHints,MediaRouter,SpellcheckService,"
         "AutofillServerCommunication,CertificateTransparencyComponentUpdater"]


def main(page, screenshot):
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if not browser:
        print("html_check: chromium is not installed (scripts/setup.sh installs it)",
              file=sys.stderr)
        return 1
    with tempfile.TemporaryDirectory() as profile:
        netlog = os.path.join(profile, "netlog.json")
        cmd = [browser, "--headless=new", "--no-sandbox", "--disable-gpu",
               "--enable-logging=stderr", "--log-level=0", f"--user-data-dir={profile}/p",
               "--host-resolver-rules=MAP * ~NOTFOUND", f"--log-net-log={netlog}",
               "--window-size=1400,2400", f"--screenshot={os.path.abspath(screenshot)}",
               *QUIET, "file://" + os.path.abspath(page)]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        console = [line for line in p.stderr.splitlines() if ":CONSOLE" in line]
        with open(netlog) as f:
            text = f.read()
        # Request starts, read as text (the log may end unclosed when the browser exits). The
        # browser's own background fetches (time, updates, accounts) go at IDLE priority even
        # with the flags above; the page's loads never do.
        starts = re.findall(
            r'\{"priority":"(\w+)","traffic_annotation":\d+,"url":"([^"]+)"\}', text)
    urls = sorted({u for prio, u in starts if prio != "IDLE"})
    remote = [u for u in urls if not u.startswith(("file:", "data:", "chrome:", "about:"))]
    ok = p.returncode == 0 and os.path.isfile(screenshot) and not console and not remote
    for line in console:
        print(f"html_check: console: {line}", file=sys.stderr)
    for u in remote:
        print(f"html_check: network request: {u}", file=sys.stderr)
    if p.returncode != 0:
        print(f"html_check: chromium exited {p.returncode}:\n{p.stderr[-2000:]}", file=sys.stderr)
    print(f"html_check: {'ok' if ok else 'FAILED'}: {page}, {len(urls)} requests, screenshot "
          f"{screenshot}", file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
