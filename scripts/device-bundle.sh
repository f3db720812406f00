#!/usr/bin/env bash
# Packs build/release/bin/oitbench with the shared libraries it needs into build/device/, for a
# machine that has a Vulkan driver but none of Debian's packages (the team's H100 runs).
# OpenImageIO links every image format it knows (video, DICOM, OpenVDB, OpenCV, ...: 350 MB);
# oitbench writes PNG and EXR only, so those format libraries are replaced by standins that define
# the symbols and symbol versions OpenImageIO imports and return an empty string (its static
# initializers and version queries call a few; nothing else reaches them when only PNG and EXR
# are written).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=build/release/bin/oitbench
out=build/device
rm -rf "$out" && mkdir -p "$out/lib" "$out/standins"
cp "$exe" "$out/oitbench"

standin_pattern='libopencv|libdcm|libof|liboflog|libavcodec|libavformat|libavutil|libswscale|libswresample|libheif|libopenjp2|libopenvdb|libraw|libfreetype|libgif'
system_pattern='^(libc|libm|libdl|librt|libpthread|ld-linux-x86-64|libstdc\+\+|libgcc_s|libvulkan)\.so'
oiio=$(ldd "$exe" | awk '/libOpenImageIO\.so/ {print $3}')
# Libraries OpenImageIO needs directly; keep the rest of the closure for the ones we keep.
mapfile -t direct < <(objdump -p "$oiio" | awk '/NEEDED/ {print $2}')
standins=()
for lib in "${direct[@]}"; do
  [[ "$lib" =~ $standin_pattern ]] && standins+=("$lib")
done
keep_closure() {  # libraries of $1, without the replaced ones and their dependencies
  ldd "$1" | awk '{print $1, $3}' | while read -r name path; do
    [[ "$name" =~ $system_pattern || -z "$path" || ! -f "$path" ]] && continue
    [[ "$name" =~ $standin_pattern ]] && continue
    echo "$path"
  done
}
{
  keep_closure "$exe"
} | sort -u >"$out/keep.txt"
# ldd lists the replaced libraries' own dependencies too; keep only what a kept library needs.
: >"$out/needed.txt"
queue=("$exe")
declare -A seen
while [ ${#queue[@]} -gt 0 ]; do
  f="${queue[0]}"; queue=("${queue[@]:1}")
  for n in $(objdump -p "$f" | awk '/NEEDED/ {print $2}'); do
    [[ "$n" =~ $system_pattern || "$n" =~ $standin_pattern || -n "${seen[$n]:-}" ]] && continue
    seen[$n]=1
    p=$(grep "/$n\$" "$out/keep.txt" || true)
    [ -n "$p" ] || { p=$(ldconfig -p | awk -v n="$n" '$1 == n {print $NF; exit}'); }
    [ -n "$p" ] || { echo "device-bundle: cannot find $n" >&2; exit 1; }
    cp -L "$p" "$out/lib/$n"
    queue+=("$p")
  done
done
# Stand-ins: every symbol OpenImageIO imports from a replaced library, with its version node.
python3 - "$oiio" "$out/standins" "${standins[@]}" <<'PY'
import subprocess, sys, os, re
oiio, outdir, libs = sys.argv[1], sys.argv[2], sys.argv[3:]
def dynsyms(path, undefined):
    flag = "--undefined-only" if undefined else "--defined-only"
    out = subprocess.run(["nm", "-D", flag, "--with-symbol-versions", "-S", path], capture_output=True, text=True).stdout
    syms = {}
    for line in out.splitlines():
        parts = line.split()
        name = parts[-1]; typ = parts[-2]
        size = int(parts[1], 16) if len(parts) == 4 else 0
        base, _, ver = name.partition("@")
        syms[base] = (typ, size, ver.lstrip("@"))
    return syms
wanted = dynsyms(oiio, True)
for lib in libs:
    path = subprocess.run(["sh", "-c", f"ldconfig -p | awk '$1 == \"{lib}\" {{print $NF; exit}}'"], capture_output=True, text=True).stdout.strip()
    have = dynsyms(path, False)
    versions = {}
    src = []
    i = 0
    for name, (typ, size, ver) in wanted.items():
        if name not in have: continue
        htyp, hsize, hver = have[name]
        versions.setdefault(hver, []).append(name)
        if htyp in "BDRVbdr" or htyp == "u":
            src.append(f'char oit_d{i}[{max(hsize, 8)}] __asm__("{name}") = {{0}};')
        else:
            src.append(f'long oit_f{i}(void) __asm__("{name}");\nlong oit_f{i}(void) {{ return (long)""; }}')
        i += 1
    base = os.path.join(outdir, lib)
    open(base + ".c", "w").write("\n".join(src) + "\n")
    script = []
    for ver, names in versions.items():
        if not ver: continue
        script.append(ver + " { global: " + " ".join(f'"{n}";' for n in names) + " };")
    # A version node OpenImageIO names must exist even when no symbol of it is used.
    open(base + ".map", "w").write("\n".join(script) + "\n")
    cmd = ["gcc", "-shared", "-fPIC", "-o", os.path.join(outdir, "..", "lib", lib), base + ".c", f"-Wl,-soname,{lib}"]
    if script: cmd.append(f"-Wl,--version-script={base}.map")
    subprocess.run(cmd, check=True)
PY
rm -rf "$out/standins" "$out/keep.txt" "$out/needed.txt"
cat >"$out/run.sh" <<'SH'
#!/usr/bin/env bash
# Runs the bundled oitbench with its libraries: device-bundle/run.sh bench --suite talk ...
here="$(cd "$(dirname "$0")" && pwd)"
LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" exec "$here/oitbench" "$@"
SH
chmod +x "$out/run.sh"
du -sh "$out"
