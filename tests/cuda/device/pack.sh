#!/usr/bin/env bash
# Packs what the GPU machine needs into .device/pack.tar.xz (git-ignored): the binaries of build-cuda, every shared
# library they load that is not glibc (libOSMesa replaced by a stub: the device machine has no Mesa and the GPU run
# renders nothing), and the test data (the YCB objects, the areas, the SDH). Run here after `cmake --build build-cuda --target settle cuda_backend_test`;
# then, with the device tool: run(command="bash tests/cuda/device/gpu_run.sh", carry=[".device"]).
set -euo pipefail
root="$(cd "$(dirname "$0")/../../.." && pwd)"
build="$root/build-cuda"
stage="$(mktemp -d)"
mkdir -p "$stage/bin" "$stage/lib" "$stage/glibc" "$stage/data/objects/ycb" "$stage/data/areas"
cp "$build/app/settle" "$build/tests/cuda_backend_test" "$stage/bin/"
mkdir -p "$root/.device"
cc -shared -fPIC -o "$stage/lib/libOSMesa.so.8" "$root/tests/cuda/device/osmesa_stub.c"
for b in "$stage"/bin/*; do
  LD_LIBRARY_PATH="$stage/lib" ldd "$b" | awk '/=> \//{print $3}'
done | sort -u | while read -r lib; do
  case "$(basename "$lib")" in
    libc.so.*|libm.so.*|ld-linux*|libpthread.so.*|libdl.so.*|librt.so.*) cp -L "$lib" "$stage/glibc/" ;;
    libOSMesa.so.*) ;;
    *) cp -L "$lib" "$stage/lib/" ;;
  esac
done
cp "$root"/../shared/data/objects/ycb/*.obj "$stage/data/objects/ycb/"
cp "$root"/../shared/data/areas/*.stl "$stage/data/areas/"
mkdir -p "$stage/data/grippers" && cp -r "$root"/../shared/data/grippers/schunk_description "$stage/data/grippers/"
du -sh "$stage"/*
tar -C "$stage" -cf - . | xz -T2 -6 > "$root/.device/pack.tar.xz"
rm -rf "$stage"
ls -la "$root/.device/pack.tar.xz"
