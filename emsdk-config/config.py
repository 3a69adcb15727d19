# Emscripten configuration for Debian's emscripten 3.1.6 (EM_CONFIG points here).
# Emscripten exec()s this file as Python inside every emcc process, which makes it the one
# place where process environment for emcc's helper tools can be set as well.
import os

EMSCRIPTEN_ROOT = '/usr/share/emscripten'
LLVM_ROOT = '/usr/bin'
BINARYEN_ROOT = '/usr'
NODE_JS = '/usr/bin/node'
LLVM_ADD_VERSION = '14'
CLANG_ADD_VERSION = '14'

# Debian ships the system libraries prebuilt and read-only; we never rebuild them.
# The cache lives in the build tree (emsdk-config/emcc sets EM_CACHE) and links to them.
FROZEN_CACHE = True

# emcc runs acorn-based JS optimisers under node; Debian installs acorn here.
os.environ.setdefault('NODE_PATH', '/usr/share/nodejs')
