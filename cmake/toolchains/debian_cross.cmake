# What the Debian cross toolchain files beside this one share; each sets
# LC_CROSS_TRIPLET (the GNU triplet of Debian's g++-<triplet> package) and
# CMAKE_SYSTEM_PROCESSOR, then includes this.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${LC_CROSS_TRIPLET}-gcc)
set(CMAKE_CXX_COMPILER ${LC_CROSS_TRIPLET}-g++)
set(CMAKE_LIBRARY_ARCHITECTURE ${LC_CROSS_TRIPLET})

# The target's libraries come from Debian's multiarch directory
# (lib/<triplet>, from packages installed as :arm64 or :armhf) under / or
# under LC_TARGET_ROOT, a tree of unpacked target packages
# (scripts/cross_check.sh makes one), never from the build machine's own.
# Headers may come from the build machine's /usr/include: Debian's GLES,
# EGL, GLM and stb headers are the same for every architecture.
set(CMAKE_TRY_COMPILE_PLATFORM_VARIABLES LC_TARGET_ROOT)
set(CMAKE_FIND_ROOT_PATH ${LC_TARGET_ROOT} /)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
# pkg-config reads the target's .pc files, and prefixes their paths with the root.
set(ENV{PKG_CONFIG_LIBDIR} "${LC_TARGET_ROOT}/usr/lib/${LC_CROSS_TRIPLET}/pkgconfig:${LC_TARGET_ROOT}/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${LC_TARGET_ROOT}")
