ace:
  debian: [libace-dev]
  gentoo: [dev-libs/ace]
  nixos: [ace]
  openembedded: [ace@meta-oe]
  ubuntu: [libace-dev]
ack:
  arch: [ack]
  debian: [ack]
  fedora: [ack]
  nixos: [ack]
  rhel: [ack]
  ubuntu:
    '*': [ack]
ack-grep:
  arch: [ack]
  debian: [ack-grep]
  fedora: [ack]
  gentoo: [sys-apps/ack]
  nixos: [ack]
  ubuntu: [ack-grep]
acl:
  arch: [acl]
  debian: [acl, libacl1-dev]
  fedora: [acl, libacl-devel]
  gentoo: [sys-apps/acl]
  nixos: [acl]
  openembedded: [acl@openembedded-core]
  rhel: [acl, libacl-devel]
  ubuntu: [acl, libacl1-dev]
acpi:
  arch: [acpi]
  debian: [acpi]
  fedora: [acpi]
  gentoo: [sys-power/acpi]
  nixos: [acpi]
  ubuntu: [acpi]
acpitool:
  debian: [acpitool]
  fedora: [acpitool]
  gentoo: [sys-power/acpitool]
  nixos: [acpitool]
  openembedded: [acpitool@meta-oe]
adwaita-icon-theme:
  arch: [adwaita-icon-theme]
  debian: [adwaita-icon-theme]
  fedora: [adwaita-icon-theme]
  gentoo: ['x11-themes/adwaita-icon-theme']
  nixos: [adwaita-icon-theme]
  openembedded: [adwaita-icon-theme@openembedded-core]
  ubuntu: [adwaita-icon-theme]
alsa-oss:
  arch: [alsa-oss]
  debian: [alsa-oss]
  gentoo: [media-libs/alsa-oss]
  nixos: [alsa-oss]
  openembedded: [alsa-oss@meta-oe]
  opensuse: [alsa-oss]
  ubuntu: [alsa-oss]
alsa-utils:
  arch: [alsa-utils]
  debian: [alsa-utils]
  fedora: [alsa-utils]
  gentoo: [media-sound/alsa-utils]
  nixos: [alsa-utils]
  openembedded: [alsa-utils@openembedded-core]
  opensuse: [alsa-utils]
  rhel: [alsa-utils]
  ubuntu: [alsa-utils]
ant:
  arch: [ant]
  debian: [ant]
  fedora: [ant]
  gentoo: [dev-java/ant]
  nixos: [ant]
  rhel: [ant]
  ubuntu: [ant]
antlr:
  arch: [antlr4, antlr4-runtime]
  debian: [antlr, libantlr-dev]
  fedora: [antlr3-C, antlr-C++]
  gentoo: [dev-java/antlr]
  nixos: [antlr]
  ubuntu: [antlr, libantlr-dev]
apache2:
  debian: [apache2]
  fedora: [httpd]
  gentoo: [www-servers/apache]
  nixos: [apacheHttpd]
  openembedded: [apache2@meta-webserver]
  ubuntu: [apache2]
apache2-mpm-prefork:
  debian:
    wheezy: [apache2-mpm-prefork]
  gentoo: ['www-servers/apache[apache2_mpms_prefork]']
  ubuntu: [apache2-mpm-prefork]
apparmor:
  arch: [apparmor]
  debian: [apparmor]
  fedora: null
  openembedded: [apparmor@meta-security]
  ubuntu: [apparmor]
apr:
  alpine: [apr, apr-util]
  arch: [apr, apr-util]
  cygwin: [libapr1, libaprutil1]
  debian: [libapr1-dev, libaprutil1-dev]
  fedora: [apr-devel, apr-util]
  freebsd: [builtin]
  gentoo: [dev-libs/apr, dev-libs/apr-util]
  macports: [apr, apr-util]
  nixos: [apr]
  openembedded: [apr@openembedded-core]
  opensuse: [libapr1, libapr-util1]
  rhel: [apr-devel, apr-util]
  slackware:
    slackpkg:
      packages: [apr, apr-util]
  ubuntu: [libapr1-dev, libaprutil1-dev]
apt-transport-https:
  debian: [apt-transport-https]
  fedora: [apt]
  ubuntu: [apt-transport-https]
aravis:
  debian: [libaravis-0.6-0, aravis-tools]
  gentoo: [media-video/aravis]
  nixos: [aravis]
  openembedded: [aravis@meta-multimedia]
  ubuntu:
    '*': [libaravis-0.8-0, aravis-tools]
    bionic: null
    focal: [libaravis-0.6-0, aravis-tools]
aravis-dev:
  debian: [libaravis-dev]
  gentoo: [media-video/aravis]
  nixos: [aravis]
  openembedded: [aravis@meta-multimedia]
  ubuntu:
    '*': [libaravis-dev]
    bionic: null
arduino-core:
  arch: [arduino]
  debian: [arduino-core]
  gentoo: [dev-embedded/arduino]
  nixos: [arduino]
  ubuntu: [arduino-core]
arista:
  debian:
    wheezy: [arista]
  ubuntu: [arista]
armadillo:
  debian: [libarmadillo-dev]
  fedora: [armadillo-devel]
  gentoo: [sci-libs/armadillo]
  nixos: [armadillo]
  ubuntu: [libarmadillo-dev]
asio:
  alpine: [asio-dev]
  arch: [asio]
  debian: [libasio-dev]
  fedora: [asio-devel]
  freebsd: [asio]
  gentoo: [dev-cpp/asio]
  nixos: [asio]
  openembedded: [asio@meta-oe]
  osx:
    homebrew:
      packages: [asio]
  rhel: [asio-devel]
  ubuntu: [libasio-dev]
assimp:
  alpine: [assimp]
  arch: [assimp]
  debian: [libassimp-dev]
  fedora: [assimp-devel]
  freebsd: [assimp]
  gentoo: [media-libs/assimp]
  macports: [assimp]
  nixos: [assimp]
  openembedded: [assimp@openembedded-core]
  opensuse: [assimp-devel]
  rhel: [assimp-devel]
  slackware: [assimp]
  ubuntu:
    '*': [libassimp-dev]
assimp-dev:
  alpine: [assimp-dev]
  arch: [assimp]
  debian: [libassimp-dev]
  fedora: [assimp-devel, zlib-devel]
  freebsd: [assimp]
  gentoo: [media-libs/assimp]
  nixos: [assimp]
  openembedded: [assimp@openembedded-core]
  opensuse: [assimp-devel]
  rhel: [assimp-devel]
  slackware: [assimp]
  ubuntu:
    '*': [libassimp-dev]
at:
  alpine: [at]
  arch: [at]
  debian: [at]
  fedora: [at]
  gentoo: [sys-process/at]
  nixos: [at]
  opensuse: [at]
  rhel: [at]
  ubuntu: [at]
at-spi2-core:
  arch: [at-spi2-core]
  debian: [at-spi2-core]
  fedora: [at-spi2-core]
  gentoo: [app-accessibility/at-spi2-core]
  nixos: [at-spi2-core]
  openembedded: [at-spi2-core@openembedded-core]
  rhel: [at-spi2-core]
  ubuntu: [at-spi2-core]
atlas:
  debian: [libatlas-base-dev]
  fedora: [atlas-devel]
  gentoo: [sci-libs/atlas]
  macports: [atlas]
  nixos: [atlas]
  rhel: [atlas-devel]
  ubuntu: [libatlas-base-dev]
autoconf:
  arch: [autoconf]
  debian: [autoconf]
  fedora: [autoconf]
  freebsd: [autoconf213, autoconf268]
  gentoo: [dev-build/autoconf]
  macports: [autoconf]
  nixos: [autoconf]
  openembedded: [autoconf@openembedded-core]
  opensuse: [autoconf]
  rhel: [autoconf]
  ubuntu: [autoconf]
autoconf-archive:
  alpine: [autoconf-archive]
  arch: [autoconf-archive]
  debian: [autoconf-archive]
  fedora: [autoconf-archive]
  gentoo: [dev-build/autoconf-archive]
  macports: [autoconf-archive]
  nixos: [autoconf-archive]
  openembedded: [autoconf-archive@openembedded-core]
  opensuse: [autoconf-archive]
  rhel: [autoconf-archive]
  ubuntu: [autoconf-archive]
automake:
  arch: [automake]
  debian: [automake]
  fedora: [automake]
  freebsd: [automake14, automake111]
  gentoo: [dev-build/automake]
  macports: [automake]
  nixos: [automake]
  openembedded: [automake@openembedded-core]
  opensuse: [automake]
  rhel: [automake]
  ubuntu: [automake]
autopoint:
  arch: [gettext]
  debian: [autopoint]
  fedora: [gettext-devel]
  ubuntu: [autopoint]
autossh:
  arch: [autossh]
  debian: [autossh]
  fedora: [autossh]
  freebsd: [autossh]
  gentoo: [net-misc/autossh]
  macports: [autossh]
  nixos: [autossh]
  openembedded: [autossh@meta-networking]
  opensuse: [autossh]
  rhel: [autossh]
  ubuntu: [autossh]
avahi-daemon:
  arch: [avahi]
  debian: [avahi-daemon]
  fedora: [avahi]
  gentoo: [net-dns/avahi]
  nixos: [avahi]
  openembedded: [avahi@openembedded-core]
  ubuntu: [avahi-daemon]
avahi-utils:
  arch: [avahi]
  debian: [avahi-utils]
  fedora: [avahi-tools]
  gentoo: [net-dns/avahi]
  nixos: [avahi]
  ubuntu: [avahi-utils]
avr-libc:
  arch: [avr-libc]
  debian: [avr-libc]
  fedora: [avr-libc]
  gentoo: [dev-embedded/avr-libc]
  nixos: [avrlibc]
  ubuntu: [avr-libc]
avrdude:
  arch: [avrdude]
  debian: [avrdude]
  fedora: [avrdude]
  gentoo: [dev-embedded/avrdude]
  nixos: [avrdude]
  ubuntu: [avrdude]
awscli:
  arch: [aws-cli]
  debian: [awscli]
  fedora: [awscli]
  gentoo: [dev-python/awscli]
  nixos: [awscli]
  rhel: [awscli]
  ubuntu: [awscli]
babeltrace:
  arch: [babeltrace]
  debian: [babeltrace]
  fedora: [babeltrace]
  gentoo: [dev-util/babeltrace]
  nixos: [babeltrace]
  openembedded: [babeltrace@openembedded-core]
  ubuntu: [babeltrace]
bandit:
  arch: [bandit]
  debian: [bandit]
  fedora: [bandit]
  gentoo: [dev-python/bandit]
  nixos: [bandit]
  opensuse: [python3-bandit]
  osx:
    homebrew:
      packages: [bandit]
  ubuntu: [bandit]
bazaar:
  arch: [breezy]
  debian: [bzr]
  freebsd: [bazaar]
  gentoo: [dev-vcs/bzr]
  macports: [bazaar]
  nixos: [breezy]
  opensuse: [bzr]
  ubuntu: [bzr]
beep:
  arch: [beep]
  debian: [beep]
  fedora: [beep]
  gentoo: [app-misc/beep]
  nixos: [beep]
  ubuntu: [beep]
benchmark:
  arch: [benchmark]
  debian:
    '*': [libbenchmark-dev]
    stretch: null
  fedora: [google-benchmark-devel]
  freebsd: [benchmark]
  gentoo: [dev-cpp/benchmark]
  nixos: [gbenchmark]
  openembedded: [google-benchmark@meta-ros2]
  rhel: [google-benchmark-devel]
  ubuntu:
    '*': [libbenchmark-dev]
binutils:
  arch: [binutils]
  debian: [binutils-dev]
  fedora: [binutils-devel]
  gentoo: [sys-devel/binutils]
  nixos: [binutils]
  openembedded: [binutils@openembedded-core]
  rhel: [binutils-devel]
  ubuntu: [binutils-dev]
bison:
  alpine: [bison]
  arch: [bison]
  debian: [bison]
  fedora: [bison]
  gentoo: [sys-devel/bison]
  macports: [bison]
  nixos: [bison]
  openembedded: [bison@openembedded-core]
  rhel: [bison]
  ubuntu: [bison]
blender:
  arch: [blender]
  debian: [blender]
  fedora: [blender]
  gentoo: [media-gfx/blender]
  nixos: [blender]
  ubuntu: [blender]
bluez:
  arch: [bluez]
  debian: [bluez]
  fedora: [bluez-libs]
  gentoo: [net-wireless/bluez]
  nixos: [bluez]
  openembedded: [bluez5@openembedded-core]
  rhel: [bluez-libs]
  ubuntu: [bluez]
bluez-hcidump:
  debian: [bluez-hcidump]
  fedora: [bluez-hcidump]
  gentoo: [net-wireless/bluez-hcidump]
boost:
  alpine: [boost-dev]
  arch: [boost]
  cygwin: [libboost-devel, libboost1.40]
  debian: [libboost-all-dev]
  fedora: [boost-devel]
  freebsd: [py27-boost-libs]
  gentoo: ['dev-libs/boost[python]']
  macports: [boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_atomic1_66_0-devel, libboost_headers1_66_0-devel, libboost_system1_66_0-devel, libboost_thread1_66_0-devel, libboost_chrono1_66_0-devel, libboost_date_time1_66_0-devel, libboost_serialization1_66_0-devel, libboost_filesystem1_66_0-devel, libboost_program_options1_66_0-devel, libboost_python-py2_7-1_66_0-devel, libboost_python-py3-1_66_0-devel, libboost_signals1_66_0-devel, libboost_regex1_66_0-devel, libboost_iostreams1_66_0-devel]
  rhel: [boost-devel, 'boost-python%{python3_pkgversion}-devel']
  slackware:
    slackpkg:
      packages: [boost]
  ubuntu: [libboost-all-dev]
box2d-dev:
  arch: [box2d]
  debian: [libbox2d-dev]
  fedora: [Box2D-devel]
  nixos: [box2d]
  openembedded: [box2d@meta-ros2]
  ubuntu: [libbox2d-dev]
bullet:
  alpine: [bullet-dev]
  arch: [bullet]
  debian: [libbullet-dev]
  fedora: [bullet-devel]
  freebsd: [bullet]
  gentoo: [sci-physics/bullet]
  macports: [bullet]
  nixos: [bullet]
  openembedded: [bullet@meta-ros-common]
  opensuse: [libbullet-devel]
  rhel: [bullet-devel]
  ubuntu:
    '*': [libbullet-dev]
bullet-extras:
  arch: [bullet]
  debian: [libbullet-extras-dev]
  fedora: [bullet-extras-devel]
  gentoo: [sci-physics/bullet]
  nixos: [bullet]
  rhel: [bullet-extras-devel]
  ubuntu: [libbullet-extras-dev]
bzip2:
  alpine: [bzip2-dev]
  arch: [bzip2]
  cygwin: [bzip2]
  debian: [libbz2-dev]
  fedora: [bzip2-devel]
  freebsd: [bzip2]
  gentoo: [app-arch/bzip2]
  macports: [bzip2]
  nixos: [bzip2]
  openembedded: [bzip2@openembedded-core]
  opensuse: [libbz2-devel]
  rhel: [bzip2-devel]
  slackware:
    slackpkg:
      packages: [bzip2]
  ubuntu: [libbz2-dev]
ca-certificates:
  arch: [ca-certificates]
  debian: [ca-certificates]
  fedora: [ca-certificates]
  freebsd: [ca_root_nss]
  gentoo: [app-misc/ca-certificates]
  nixos: [cacert]
  openembedded: [ca-certificates@openembedded-core]
  opensuse: [ca-certificates]
  rhel: [ca-certificates]
  ubuntu: [ca-certificates]
can-utils:
  debian: [can-utils]
  fedora: [can-utils]
  nixos: [can-utils]
  openembedded: [can-utils@meta-oe]
  ubuntu: [can-utils]
cargo:
  arch: [rust]
  debian: [cargo]
  fedora: [cargo]
  gentoo: [virtual/rust]
  nixos: [cargo]
  openembedded: [cargo@openembedded-core]
  opensuse: [cargo]
  rhel: [cargo]
  ubuntu: [cargo]
castxml:
  debian: [castxml]
  fedora: [castxml]
  macports: [castxml]
  nixos: [castxml]
  openembedded: [castxml@meta-oe]
  ubuntu: [castxml]
catch2:
  alpine: [catch2]
  arch: [catch2]
  debian: [catch2]
  fedora: [catch2-devel]
  freebsd: [catch2]
  gentoo: [dev-cpp/catch]
  nixos: [catch2]
  openembedded: [catch2@meta-oe]
  rhel:
    '*': [catch2-devel]
    '8': null
  ubuntu:
    '*': [catch2]
    focal: null
cbindgen:
  alpine: [cbindgen]
  arch: [cbindgen]
  debian: [cbindgen]
  fedora: [cbindgen]
  rhel:
    '*': [cbindgen]
    '8': null
  ubuntu:
    '*': [cbindgen]
    focal: null
cccc:
  debian: [cccc]
  gentoo: [dev-util/cccc]
  nixos: [cccc]
  ubuntu: [cccc]
cdk:
  debian:
    '*': [libcdk5t64]
    bookworm: [libcdk5nc6]
    bullseye: [libcdk5nc6]
  fedora: [cdk]
  gentoo: [dev-libs/cdk]
  nixos: [cdk]
  ubuntu:
    '*': [libcdk5t64]
    focal: [libcdk5nc6]
    jammy: [libcdk5nc6]
cdk-dev:
  debian: [libcdk5-dev]
  fedora: [cdk-devel]
  gentoo: [dev-libs/cdk]
  nixos: [cdk]
  ubuntu: [libcdk5-dev]
cgal:
  arch: [cgal]
  debian: [libcgal-dev]
  fedora: [CGAL-devel]
  gentoo: [sci-mathematics/cgal]
  nixos: [cgal_5]
  ubuntu: [libcgal-dev]
cgal-qt5-dev:
  arch: [cgal]
  debian: [libcgal-qt5-dev]
  fedora: [CGAL-devel]
  gentoo: ['sci-mathematics/cgal[qt5]']
  ubuntu: [libcgal-qt5-dev]
chafa:
  arch: [chafa]
  debian: [chafa]
  fedora: [chafa]
  nixos: [chafa]
  rhel: [chafa]
  ubuntu: [chafa]
checkinstall:
  debian: [checkinstall]
  nixos: [checkinstall]
  ubuntu: [checkinstall]
chromedriver:
  alpine: [chromium-chromedriver]
  arch: [chromium]
  debian: [chromium-driver]
  fedora: [chromedriver]
  gentoo: [www-apps/chromedriver-bin]
  macports: [chromedriver]
  nixos: [chromedriver]
  opensuse: [chromedriver]
  rhel: [chromedriver]
  ubuntu: [chromium-chromedriver]
chromium-browser:
  arch: [chromium]
  debian: [chromium]
  fedora: [chromium]
  gentoo: [www-client/chromium]
  nixos: [chromium]
  rhel: [chromium]
  ubuntu: [chromium-browser]
chrony:
  arch: [chrony]
  debian: [chrony]
  fedora: [chrony]
  gentoo: [net-misc/chrony]
  nixos: [chrony]
  openembedded: [chrony@meta-networking]
  opensuse: [chrony]
  rhel: [chrony]
  ubuntu: [chrony]
clang:
  arch: [clang]
  debian: [clang]
  fedora: [clang]
  gentoo: [sys-devel/clang]
  nixos: [clang]
  openembedded: [clang@openembedded-core]
  rhel:
    '*': [clang]
    '7': null
  ubuntu: [clang]
clang-format:
  alpine: [clang]
  arch: [clang]
  debian: [clang-format]
  fedora: [clang-tools-extra, git-clang-format]
  freebsd: [llvm]
  gentoo: [sys-devel/clang]
  nixos: [clang]
  openembedded: [clang@openembedded-core]
  opensuse: [clang]
  osx:
    homebrew:
      packages: [clang-format]
  rhel:
    '*': [clang-tools-extra, git-clang-format]
    '7': null
  ubuntu: [clang-format]
clang-tidy:
  alpine: [clang-extra-tools]
  arch: [clang]
  debian: [clang-tidy]
  fedora: [clang-tools-extra]
  freebsd: [llvm]
  gentoo: [sys-devel/clang]
  nixos: [clang]
  openembedded: [clang@openembedded-core]
  opensuse: [clang]
  rhel:
    '*': [clang-tools-extra]
    '7': null
  ubuntu:
    '*': [clang-tidy]
clangd:
  alpine: [clang-extra-tools]
  arch: [clang]
  debian: [clangd]
  fedora: [clang-tools-extra]
  gentoo: [sys-devel/clang]
  nixos: [clang]
  openembedded: [clang@openembedded-core]
  opensuse: [clang]
  rhel: [clang-tools-extra]
  ubuntu: [clangd]
cli11:
  arch: [cli11]
  debian: [libcli11-dev]
  fedora: [cli11-devel]
  gentoo: [dev-cpp/cli11]
  nixos: [cli11]
  openembedded: [cli11@meta-oe]
  rhel: [cli11-devel]
  ubuntu:
    '*': [libcli11-dev]
    'focal': null
cmake:
  alpine: [cmake]
  arch: [cmake]
  debian: [cmake]
  fedora: [cmake]
  freebsd: [cmake]
  gentoo: [dev-build/cmake]
  macports: [cmake]
  nixos: [cmake]
  openembedded: [cmake@openembedded-core]
  opensuse: [cmake]
  rhel: [cmake3]
  slackware:
    slackpkg:
      packages: [cmake]
  ubuntu: [cmake]
coinor-libcbc-dev:
  debian: [coinor-libcbc-dev]
  fedora: [coin-or-Cbc-devel]
  gentoo: [sci-libs/coinor-cbc]
  nixos: [cbc]
  ubuntu: [coinor-libcbc-dev]
coinor-libcbc3:
  debian: [coinor-libcbc3]
  fedora: [coin-or-Cbc]
  nixos: [cbc]
  ubuntu: [coinor-libcbc3]
coinor-libcgl-dev:
  debian: [coinor-libcgl-dev]
  fedora: [coin-or-Cgl-devel]
  gentoo: [sci-libs/coinor-cgl]
  nixos: [cbc]
  ubuntu: [coinor-libcgl-dev]
coinor-libclp-dev:
  debian: [coinor-libclp-dev]
  fedora: [coin-or-Clp-devel]
  gentoo: [sci-libs/coinor-clp]
  nixos: [clp]
  ubuntu: [coinor-libclp-dev]
coinor-libcoinutils-dev:
  debian: [coinor-libcoinutils-dev]
  fedora: [coin-or-CoinUtils-devel]
  gentoo: [sci-libs/coinor-utils]
  nixos: [cbc]
  rhel:
    '7': [coin-or-CoinUtils-devel]
  ubuntu: [coinor-libcoinutils-dev]
coinor-libipopt-dev:
  debian: [coinor-libipopt-dev]
  fedora: [coin-or-Ipopt-devel]
  gentoo: [sci-libs/ipopt]
  nixos: [ipopt]
  rhel:
    '7': [coin-or-Ipopt-devel]
  ubuntu: [coinor-libipopt-dev]
coinor-libosi-dev:
  debian: [coinor-libosi-dev]
  fedora: [coin-or-Osi-devel]
  gentoo: [sci-libs/coinor-osi]
  nixos: [osi]
  ubuntu: [coinor-libosi-dev]
collada-dom:
  debian:
    buster: [libcollada-dom2.4-dp-dev]
    stretch: [libcollada-dom2.4-dp-dev]
  fedora: [collada-dom-devel]
  freebsd: [collada-dom]
  gentoo: [dev-libs/collada-dom]
  macports: [collada-dom]
  nixos: [collada-dom]
  openembedded: [collada-dom@meta-ros-common]
  slackware: [collada-dom]
  ubuntu:
    '*': [libcollada-dom2.4-dp-dev]
collectd:
  debian: [collectd]
  fedora: [collectd]
  gentoo: [app-metrics/collectd]
  nixos: [collectd]
  ubuntu: [collectd]
collectd-utils:
  debian: [collectd-utils]
  fedora: [collectd-utils]
  ubuntu: [collectd-utils]
comedi:
  debian: [libcomedi-dev]
  nixos: [comedilib]
  ubuntu: [libcomedi-dev]
coreutils:
  arch: [coreutils]
  debian: [coreutils]
  fedora: [coreutils]
  gentoo: [sys-apps/coreutils]
  nixos: [coreutils]
  openembedded: [coreutils@openembedded-core]
  ubuntu: [coreutils]
couchdb:
  arch: [couchdb]
  debian: [couchdb]
  fedora: [couchdb]
  gentoo: [dev-db/couchdb]
  nixos: [couchdb3]
  ubuntu: [couchdb]
cppad:
  debian: [cppad]
  fedora: [cppad]
  gentoo: [sci-libs/coinor-cppad]
  ubuntu: [cppad]
cppcheck:
  alpine: [cppcheck]
  arch: [cppcheck]
  debian: [cppcheck]
  fedora: [cppcheck]
  freebsd: [cppcheck]
  gentoo: [dev-util/cppcheck]
  nixos: [cppcheck]
  openembedded: [cppcheck@meta-ros-common]
  osx:
    homebrew:
      packages: [cppcheck]
  rhel: [cppcheck]
  ubuntu: [cppcheck]
cppunit:
  alpine: [cppunit]
  arch: [cppunit]
  debian: [libcppunit-dev]
  fedora: [cppunit-devel]
  freebsd: [cppunit]
  gentoo: [dev-util/cppunit]
  macports: [cppunit]
  nixos: [cppunit]
  openembedded: [cppunit@meta-oe]
  opensuse: [cppunit-devel]
  rhel: [cppunit-devel]
  slackware: [cppunit]
  ubuntu: [libcppunit-dev]
cpuburn:
  debian: [cpuburn]
  ubuntu: [cpuburn]
crypto++:
  arch: [crypto++]
  debian: [libcrypto++-dev]
  fedora: [cryptopp-devel]
  gentoo: [dev-libs/crypto++]
  nixos: [cryptopp]
  ubuntu: [libcrypto++-dev]
curl:
  alpine: [curl-dev]
  arch: [curl]
  debian: [libcurl4-openssl-dev, curl]
  fedora: [libcurl-devel, curl]
  freebsd: [curl]
  gentoo: [net-misc/curl]
  macports: [curl]
  nixos: [curl]
  openembedded: [curl@openembedded-core]
  opensuse: [libcurl-devel, curl]
  rhel: [libcurl-devel, curl]
  slackware:
    slackpkg:
      packages: [curl]
  ubuntu: [libcurl4-openssl-dev, curl]
curlpp-dev:
  debian:
    '*': [libcurlpp-dev]
    buster: null
    stretch: null
  fedora: [curlpp-devel]
  nixos: [curlpp]
  openembedded: [curlpp@meta-networking]
  ubuntu: [libcurlpp-dev]
cvs:
  arch: [cvs]
  debian: [cvs]
  fedora: [cvs]
  gentoo: [dev-vcs/cvs]
  nixos: [cvs]
  ubuntu: [cvs]
cwiid:
  debian:
    '*': [libcwiid1t64]
    bookworm: [libcwiid1]
  gentoo: [app-misc/cwiid]
  nixos: [cwiid]
  opensuse: [libcwiid1]
  ubuntu:
    '*': [libcwiid1t64]
    focal: [libcwiid1]
    jammy: [libcwiid1]
cwiid-dev:
  debian: [libcwiid-dev]
  gentoo: [app-misc/cwiid]
  nixos: [cwiid]
  opensuse: [libcwiid-devel]
  ubuntu: [libcwiid-dev]
daemontools:
  debian: [daemontools]
  gentoo: [virtual/daemontools]
  nixos: [daemontools]
  openembedded: [daemontools@meta-oe]
  ubuntu: [daemontools]
darknet:
  debian: [darknet]
  ubuntu: [darknet]
dcraw:
  arch: [dcraw]
  debian: [dcraw]
  fedora: [dcraw]
  gentoo: [media-gfx/dcraw]
  nixos: [dcraw]
  opensuse: [dcraw]
  ubuntu: [dcraw]
debhelper:
  debian: [debhelper]
  fedora: [debhelper]
  ubuntu: [debhelper]
debtree:
  debian: [debtree]
  ubuntu: [debtree]
devilspie2:
  debian: [devilspie2]
  fedora: [devilspie2]
  gentoo: [x11-misc/devilspie2]
  nixos: [devilspie2]
  openembedded: [devilspie2@meta-gnome]
  rhel: [devilspie2]
  ubuntu: [devilspie2]
devscripts:
  debian: [devscripts]
  fedora: [devscripts]
  gentoo: [dev-util/checkbashisms]
  nixos: [debian-devscripts]
  ubuntu: [devscripts]
dfu-util:
  arch: [dfu-util]
  debian: [dfu-util]
  fedora: [dfu-util]
  gentoo: [app-mobilephone/dfu-util]
  nixos: [dfu-util]
  openembedded: [dfu-util@meta-oe]
  ubuntu: [dfu-util]
dh-python:
  debian: [dh-python]
  ubuntu: [dh-python]
disper:
  debian: [disper]
  nixos: [disper]
  ubuntu: [disper]
dkms:
  arch: [dkms]
  debian: [dkms]
  fedora: [dkms]
  gentoo: [sys-kernel/dkms]
  nixos: []
  openembedded: []
  opensuse: [dkms]
  rhel: [dkms]
  ubuntu: [dkms]
dnsmasq:
  arch: [dnsmasq]
  debian: [dnsmasq]
  fedora: [dnsmasq]
  gentoo: [net-dns/dnsmasq]
  nixos: [dnsmasq]
  openembedded: [dnsmasq@meta-networking]
  ubuntu: [dnsmasq]
docker-compose:
  arch: [docker-compose]
  debian: [docker-compose]
  fedora: [docker-compose]
  nixos: [docker-compose]
  openembedded: [docker-compose@meta-virtualization]
  ubuntu: [docker-compose]
docker.io:
  debian:
    '*': [docker.io]
    stretch: null
    wheezy: null
  fedora: [docker]
  nixos: [docker]
  ubuntu: [docker.io]
doxygen:
  arch: [doxygen]
  debian: [doxygen]
  fedora: [doxygen]
  freebsd: [doxygen]
  gentoo: [app-text/doxygen]
  macports: [doxygen]
  nixos: [doxygen]
  openembedded: [doxygen@meta-oe]
  opensuse: [doxygen]
  rhel: [doxygen]
  ubuntu: [doxygen]
dpkg:
  arch: [dpkg]
  debian: [dpkg]
  fedora: [dpkg]
  gentoo: [app-arch/dpkg]
  nixos: [dpkg]
  openembedded: [dpkg@openembedded-core]
  rhel: [dpkg]
  ubuntu: [dpkg]
dpkg-dev:
  debian: [dpkg-dev]
  fedora: [dpkg-dev]
  nixos: [dpkg]
  openembedded: [dpkg@openembedded-core]
  ubuntu: [dpkg-dev]
dvipng:
  arch: [texlive-bin]
  debian: [dvipng]
  fedora: [texlive-dvipng-bin]
  gentoo: [app-text/dvipng]
  opensuse: [texlive-dvipng-bin]
  ubuntu: [dvipng]
e2fsprogs:
  alpine: [e2fsprogs]
  arch: [e2fsprogs]
  debian: [e2fsprogs]
  fedora: [e2fsprogs]
  gentoo: [sys-fs/e2fsprogs]
  macports: [e2fsprogs]
  nixos: [e2fsprogs]
  opensuse: [e2fsprogs]
  rhel: [e2fsprogs]
  ubuntu: [e2fsprogs]
eclipse:
  debian: [eclipse, eclipse-rcp, eclipse-xsd, eclipse-pde]
  gentoo: [dev-java/ant-eclipse-ecj, dev-java/eclipse-ecj]
  ubuntu:
    karmic: [eclipse, eclipse-platform, eclipse-rcp, eclipse-pde]
ed:
  arch: [ed]
  debian: [ed]
  fedora: [ed]
  nixos: [ed]
  ubuntu: [ed]
edac-utils:
  debian: [edac-utils]
  fedora: [edac-utils]
  nixos: [edac-utils]
  rhel: [edac-utils]
  ubuntu: [edac-utils]
eigen:
  alpine: [eigen-dev]
  arch: [eigen]
  debian: [libeigen3-dev]
  fedora: [eigen3-devel]
  freebsd: [eigen]
  gentoo: [dev-cpp/eigen]
  macports: [eigen3]
  nixos: [eigen]
  openembedded: [libeigen@meta-oe]
  opensuse: [eigen3-devel]
  rhel: [eigen3-devel]
  slackware:
    slackpkg:
      packages: [eigen3]
  ubuntu: [libeigen3-dev]
eigen2:
  debian:
    wheezy: [libeigen2-dev]
  freebsd: [eigen2]
  gentoo: ['dev-cpp/eigen:2']
  nixos: [eigen2]
  opensuse: [libeigen2-devel]
  ubuntu: [libeigen2-dev]
emacs:
  arch: [emacs]
  debian: [emacs]
  fedora: [emacs]
  freebsd: [emacs]
  gentoo: [virtual/emacs]
  nixos: [emacs]
  openembedded: [emacs@meta-oe]
  ubuntu: [emacs]
embree:
  arch: [embree]
  debian:
    bullseye: [libembree-dev]
  fedora: [embree]
  nixos: [embree]
  ubuntu:
    '*': [libembree-dev]
    bionic: null
enblend:
  arch: [enblend-enfuse]
  debian: [enblend]
  fedora: [enblend]
  gentoo: [media-gfx/enblend]
  nixos: [enblend-enfuse]
  ubuntu: [enblend]
enet:
  arch: [enet]
  debian: [libenet-dev]
  fedora: [enet-devel]
  gentoo: [net-libs/enet]
  nixos: [enet]
  ubuntu: [libenet-dev]
espeak:
  debian: [espeak]
  fedora: [espeak]
  gentoo: [app-accessibility/espeak]
  nixos: [espeak]
  openembedded: [espeak@meta-oe]
  ubuntu: [espeak]
ethtool:
  alpine: [ethtool]
  arch: [ethtool]
  debian: [ethtool]
  fedora: [ethtool]
  gentoo: [ethtool]
  nixos: [ethtool]
  openembedded: [ethtool@openembedded-core]
  opensuse: [ethtool]
  rhel: [ethtool]
  ubuntu: [ethtool]
euslisp:
  debian: [euslisp]
  ubuntu:
    jammy: [euslisp]
euslisp-dev:
  debian: [euslisp-dev]
  ubuntu:
    jammy: [euslisp-dev]
exfat-fuse:
  debian: [exfat-fuse]
  gentoo: [sys-fs/fuse-exfat]
  ubuntu: [exfat-fuse]
exfat-utils:
  arch: [exfat-utils]
  debian: [exfat-utils]
  gentoo: [sys-fs/exfat-utils]
  nixos: [exfat]
  ubuntu: [exfat-utils]
exiv2:
  alpine: [exiv2]
  arch: [exiv2]
  debian: [exiv2]
  fedora: [exiv2]
  gentoo: [media-gfx/exiv2]
  nixos: [exiv2]
  opensuse: [exiv2]
  osx:
    homebrew:
      packages: [exiv2]
  rhel: [exiv2]
  ubuntu: [exiv2]
f2c:
  debian: [f2c, libf2c2, libf2c2-dev]
  fedora: [f2c, f2c-libs]
  gentoo: [dev-lang/f2c]
  nixos: [libf2c]
  ubuntu: [f2c, libf2c2, libf2c2-dev]
fakeroot:
  arch: [fakeroot]
  debian: [fakeroot]
  fedora: [fakeroot]
  gentoo: [sys-apps/fakeroot]
  nixos: [fakeroot]
  rhel: [fakeroot]
  ubuntu: [fakeroot]
fcgi:
  arch: [fcgi, mod_fcgid, spawn-fcgi]
  debian: [libfcgi-dev, libapache2-mod-fastcgi, spawn-fcgi]
  fedora: [fcgi, mod_fcgid, spawn-fcgi]
  gentoo: [dev-ruby/fcgi]
  openembedded: [fcgi@meta-webserver]
  ubuntu: [libfcgi-dev, libapache2-mod-fastcgi, spawn-fcgi]
festival:
  arch: [festival, festival-english]
  debian: [festival, festvox-kallpc16k]
  fedora: [festival, festvox-kal-diphone]
  gentoo: [app-accessibility/festival]
  nixos: [festival-stub]
  openembedded: [festival@meta-ros1]
  ubuntu: [festival, festvox-kallpc16k]
festival-dev:
  arch: [festival]
  debian: [festival-dev]
  fedora: [festival-devel, festvox-kal-diphone]
  gentoo: [app-accessibility/festival]
  ubuntu: [festival-dev]
ffmpeg:
  arch: [ffmpeg]
  debian:
    '*': [ffmpeg, libavcodec-dev, libavformat-dev, libavutil-dev, libswscale-dev]
  fedora: [ffmpeg-free-devel, libavcodec-free-devel, libavformat-free-devel, libavutil-free-devel, libswscale-free-devel]
  freebsd: [ffmpeg]
  gentoo: [virtual/ffmpeg]
  macports: [ffmpeg]
  nixos: [ffmpeg]
  openembedded: [ffmpeg@openembedded-core]
  opensuse: [ffmpeg-4-libavcodec-devel, ffmpeg-4-libavdevice-devel, ffmpeg-4-libavfilter-devel, ffmpeg-4-libavformat-devel, ffmpeg-4-libavresample-devel, ffmpeg-4-libavutil-devel, ffmpeg-4-libpostproc-devel, ffmpeg-4-libswresample-devel, ffmpeg-4-libswscale-devel, ffmpeg-4-private-devel]
  rhel:
    '*': [ffmpeg-free-devel, libavcodec-free-devel, libavformat-free-devel, libavutil-free-devel, libswscale-free-devel]
    '8': null
  slackware: [ffmpeg]
  ubuntu:
    '*': [ffmpeg, libavcodec-dev, libavformat-dev, libavutil-dev, libswscale-dev]
ffmpeg-dev:
  alpine: [ffmpeg-dev]
  arch: [ffmpeg]
  debian:
    '*': [libavcodec-dev, libavdevice-dev, libavfilter-dev, libavformat-dev, libavutil-dev, libswresample-dev, libswscale-dev]
    bookworm: [libavcodec-dev, libavdevice-dev, libavfilter-dev, libavformat-dev, libavutil-dev, libpostproc-dev, libswresample-dev, libswscale-dev]
  fedora: [ffmpeg-free-devel]
  freebsd: [ffmpeg]
  gentoo: [virtual/ffmpeg]
  macports: [ffmpeg]
  nixos: [ffmpeg]
  openembedded: [ffmpeg@openembedded-core]
  opensuse: [ffmpeg-4-libavcodec-devel, ffmpeg-4-libavdevice-devel, ffmpeg-4-libavfilter-devel, ffmpeg-4-libavformat-devel, ffmpeg-4-libavresample-devel, ffmpeg-4-libavutil-devel, ffmpeg-4-libpostproc-devel, ffmpeg-4-libswresample-devel, ffmpeg-4-libswscale-devel, ffmpeg-4-private-devel]
  rhel:
    '*': [ffmpeg-free-devel]
    '8': null
  slackware: [ffmpeg]
  ubuntu:
    '*': [libavcodec-dev, libavdevice-dev, libavfilter-dev, libavformat-dev, libavutil-dev, libswresample-dev, libswscale-dev]
    focal: [libavcodec-dev, libavdevice-dev, libavfilter-dev, libavformat-dev, libavutil-dev, libpostproc-dev, libswresample-dev, libswscale-dev]
    jammy: [libavcodec-dev, libavdevice-dev, libavfilter-dev, libavformat-dev, libavutil-dev, libpostproc-dev, libswresample-dev, libswscale-dev]
    noble: [libavcodec-dev, libavdevice-dev, libavfilter-dev, libavformat-dev, libavutil-dev, libpostproc-dev, libswresample-dev, libswscale-dev]
ffmpeg2theora:
  arch: [ffmpeg2theora]
  debian: [ffmpeg2theora]
  gentoo: [media-video/ffmpeg2theora]
  ubuntu: [ffmpeg2theora]
file:
  arch: [file]
  debian: [file]
  fedora: [file]
  freebsd: [file]
  gentoo: [sys-apps/file]
  nixos: [file]
  openembedded: [file@openembedded-core]
  rhel: [file]
  ubuntu: [file]
filezilla:
  arch: [filezilla]
  debian: [filezilla]
  fedora: [filezilla]
  gentoo: [net-ftp/filezilla]
  nixos: [filezilla]
  ubuntu: [filezilla]
flac:
  arch: [flac]
  debian: [flac]
  fedora: [flac]
  gentoo: [media-libs/flac]
  nixos: [flac]
  openembedded: [flac@openembedded-core]
  ubuntu: [flac]
flawfinder:
  arch: [flawfinder]
  debian: [flawfinder]
  fedora: [flawfinder]
  gentoo: [dev-util/flawfinder]
  nixos: [flawfinder]
  ubuntu: [flawfinder]
flex:
  arch: [flex]
  debian: [flex]
  fedora: [flex]
  gentoo: [sys-devel/flex]
  macports: [flex]
  nixos: [flex]
  openembedded: [flex@openembedded-core]
  opensuse: [flex]
  rhel: [flex]
  ubuntu: [flex]
flite:
  alpine: [flite]
  arch: [flite]
  debian: [flite]
  fedora: [flite]
  gentoo: [app-accessibility/flite]
  nixos: [flite]
  rhel: [flite]
  ubuntu: [flite]
fltk:  # Consider using the libfltk-dev and fluid (fltk runtime) keys instead.
  arch: [fltk]
  debian: [libfltk1.1-dev]
  fedora: [fltk-devel, fltk-fluid]
  freebsd: [fltk]
  gentoo: [=x11-libs/fltk-1*]
  macports: [fltk]
  nixos: [fltk]
  openembedded: [fltk@meta-oe]
  opensuse: [fltk-devel]
  slackware: [fltk]
  ubuntu:
    bionic: [fluid, libfltk1.3-dev]
    focal: [fluid, libfltk1.3-dev]
fluid:
  arch: [fltk]
  debian: [libfltk1.1-dev]
  fedora: [fltk-fluid]
  freebsd: [fltk]
  gentoo: [=x11-libs/fltk-1*]
  macports: [fltk]
  nixos: [fltk]
  opensuse: [fltk-devel]
  ubuntu: [fluid]
fluidsynth:
  alpine: [fluidsynth]
  arch: [fluidsynth]
  debian: [fluidsynth]
  fedora: [fluidsynth]
  nixos: [fluidsynth]
  openembedded: [fluidsynth@meta-multimedia]
  opensuse: [fluidsynth]
  rhel: [fluidsynth]
  ubuntu: [fluidsynth]
fmt:
  arch: [fmt]
  debian: [libfmt-dev]
  fedora: [fmt-devel]
  gentoo: [dev-libs/libfmt]
  nixos: [fmt]
  openembedded: [fmt@openembedded-core]
  osx:
    homebrew:
      packages: [fmt]
  rhel: [fmt-devel]
  ubuntu: [libfmt-dev]
fonts-noto:
  alpine: [font-noto]
  arch: [noto-fonts]
  debian: [fonts-noto]
  fedora: [google-noto-sans-mono-fonts, google-noto-serif-fonts]
  gentoo: [media-fonts/noto]
  nixos: [noto-fonts]
  ubuntu: [fonts-noto]
fonts-roboto:
  arch: [ttf-roboto]
  debian: [fonts-roboto-hinted, fonts-roboto-unhinted]
  fedora: [google-roboto-fonts, google-roboto-condensed-fonts]
  ubuntu: [fonts-roboto-hinted, fonts-roboto-unhinted]
fping:
  arch: [fping]
  debian: [fping]
  fedora: [fping]
  gentoo: [net-analyzer/fping]
  nixos: [fping]
  openembedded: [fping@meta-networking]
  ubuntu: [fping]
freeimage:
  arch: [freeimage]
  debian: [libfreeimage-dev]
  fedora: [freeimage-devel]
  gentoo: [media-libs/freeimage]
  macports: [freeimage]
  nixos: [freeimage]
  rhel: [freeimage-devel]
  ubuntu: [libfreeimage-dev]
freetype:
  alpine: [freetype]
  arch: [freetype2]
  debian: [libfreetype6]
  fedora: [freetype]
  gentoo: [media-libs/freetype]
  macports: [freetype]
  nixos: [freetype]
  openembedded: [freetype@openembedded-core]
  ubuntu: [libfreetype6]
fsharp:
  debian: [fsharp]
  gentoo: [dev-lang/fsharp]
  nixos: [fsharp]
  openembedded: [fsharp@meta-mono]
  ubuntu: [fsharp]
fswebcam:
  fedora: [fswebcam]
  nixos: [fswebcam]
  rhel:
    '*': [fswebcam]
    '7': null
  ubuntu: [fswebcam]
ftdi-eeprom:
  arch: [libftdi]
  debian: [ftdi-eeprom]
  fedora: [libftdi-devel, libftdi-c++-devel]
  gentoo: [dev-embedded/ftdi_eeprom]
  nixos: [libftdi]
  openembedded: [libftdi@meta-oe]
  rhel: [libftdi-devel, libftdi-c++-devel]
  ubuntu: [ftdi-eeprom]
fxload:
  debian: [fxload]
  fedora: [fxload]
  nixos: [fxload]
  ubuntu: [fxload]
fzf:
  alpine: [fzf]
  arch: [fzf]
  debian: [fzf]
  fedora: [fzf]
  gentoo: [app-shells/fzf]
  nixos: [fzf]
  opensuse: [fzf]
  rhel: [fzf]
  ubuntu: [fzf]
g++-10:
  debian:
    bullseye: [g++-10]
  ubuntu:
    focal: [g++-10]
    jammy: [g++-10]
g++-5-arm-linux-gnueabihf:
  ubuntu: [g++-5-arm-linux-gnueabihf]
g++-5-multilib:
  ubuntu: [g++-5-multilib]
g++-multilib:
  debian: [g++-multilib]
  fedora: [gcc-c++, glibc-devel, 'glibc-devel(%{__isa_name}-32)', glibc-static, 'glibc-static(%{__isa_name}-32)', libstdc++-devel, 'libstdc++-devel(%{__isa_name}-32)', libstdc++-static, 'libstdc++-static(%{__isa_name}-32)']
  gentoo: [sys-devel/multilib-gcc-wrapper]
  ubuntu: [g++-multilib]
g++-static:
  arch: [gcc]
  debian: [g++]
  fedora: [gcc-c++, glibc-devel, glibc-static, libstdc++-devel, libstdc++-static]
  gentoo: [sys-devel/gcc]
  nixos: []
  openembedded: []
  opensuse: [gcc-c++, glibc-devel, libstdc++-devel]
  rhel: [gcc-c++, glibc-devel, glibc-static, libstdc++-devel, libstdc++-static]
  ubuntu: [g++]
gamin:
  debian: [gamin]
  ubuntu: [gamin]
gawk:
  arch: [gawk]
  debian: [gawk]
  fedora: [gawk]
  gentoo: [sys-apps/gawk]
  nixos: [gawk]
  openembedded: [gawk@openembedded-core]
  ubuntu: [gawk]
gazebo:
  arch: [gazebo]
  debian:
    buster: [gazebo11]
    stretch: [gazebo9]
  fedora: [gazebo]
  gentoo: [sci-electronics/gazebo]
  nixos: [gazebo]
  slackware: [gazebo]
  ubuntu:
    bionic: [gazebo9]
    focal: [gazebo11]
    jammy: [gazebo]
gazebo11:
  debian:
    buster: [gazebo11]
  gentoo: [=sci-electronics/gazebo-11*]
  nixos: [gazebo_11]
  ubuntu:
    focal: [gazebo11]
    jammy: [gazebo]
gazebo5:
  arch: [gazebo]
  gentoo: [=sci-electronics/gazebo-5*]
  ubuntu: [gazebo5]
gazebo7:
  arch: [gazebo]
  debian:
    buster: [gazebo7]
    stretch: [gazebo7]
  gentoo: [=sci-electronics/gazebo-7*]
  nixos: [gazebo_7]
  slackware: [gazebo]
  ubuntu: [gazebo7]
gazebo9:
  debian:
    buster: [gazebo9]
    stretch: [gazebo9]
  gentoo: [sci-electronics/gazebo]
  nixos: [gazebo_9]
  openembedded: []
  ubuntu:
    bionic: [gazebo9]
gcc-arm-none-eabi:
  arch: [arm-none-eabi-gcc]
  debian: [gcc-arm-none-eabi]
  fedora: [arm-none-eabi-gcc-cs]
  gentoo: [sys-devel/crossdev]
  openembedded: [gcc-arm-none-eabi@meta-arm-toolchain]
  ubuntu: [gcc-arm-none-eabi]
gcc-avr:
  arch: [avr-gcc]
  debian: [gcc-avr]
  fedora: [avr-gcc]
  gentoo: [sys-devel/crossdev]
  ubuntu: [gcc-avr]
gcc-multilib:
  debian: [gcc-multilib]
  fedora: [gcc, glibc-devel, 'glibc-devel(%{__isa_name}-32)', glibc-static, 'glibc-static(%{__isa_name}-32)']
  gentoo: [sys-devel/multilib-gcc-wrapper]
  ubuntu: [gcc-multilib]
gcc-static:
  fedora: [gcc, glibc-devel, glibc-static]
  ubuntu: [gcc]
gccxml:
  arch: [gccxml-git]
  debian: [gccxml]
  gentoo: [dev-cpp/gccxml]
  macports: [gccxml-devel]
  ubuntu: [gccxml]
gcovr:
  arch: [gcovr]
  debian: [gcovr]
  fedora: [gcovr]
  gentoo: [dev-util/gcovr]
  nixos: [gcovr]
  ubuntu: [gcovr]
gdal-bin:
  arch: [gdal]
  debian: [gdal-bin]
  fedora: [gdal]
  gentoo: [sci-libs/gdal]
  nixos: [gdal]
  ubuntu: [gdal-bin]
geographiclib:
  debian:
    '*': [libgeographiclib-dev]
    bullseye: [libgeographic-dev]
  fedora: [GeographicLib-devel]
  gentoo: [sci-geosciences/GeographicLib]
  nixos: [geographiclib]
  openembedded: [geographiclib@meta-ros-common]
  rhel: [GeographicLib-devel]
  ubuntu:
    '*': [libgeographiclib-dev]
    focal: [libgeographic-dev]
    jammy: [libgeographic-dev]
geographiclib-tools:
  debian: [geographiclib-tools]
  fedora: [GeographicLib]
  gentoo: [sci-geosciences/GeographicLib]
  nixos: [geographiclib]
  openembedded: [geographiclib@meta-ros-common]
  rhel: [GeographicLib]
  ubuntu: [geographiclib-tools]
geos:
  arch: [geos]
  debian: [libgeos-dev]
  fedora: [geos-devel]
  gentoo: [sci-libs/geos]
  nixos: [geos]
  openembedded: [geos@meta-oe]
  rhel: [geos-devel]
  ubuntu: [libgeos-dev]
gettext-base:
  arch: [gettext]
  debian: [gettext-base]
  fedora: [gettext]
  gentoo: [sys-devel/gettext]
  nixos: [gettext]
  ubuntu: [gettext-base]
gforth:
  debian: [gforth]
  fedora: [gforth]
  gentoo: [dev-lang/gforth]
  macports: [gforth]
  nixos: [gforth]
  ubuntu: [gforth]
gfortran:
  arch: [gcc-fortran]
  debian: [gfortran]
  fedora: [gcc-gfortran]
  gentoo: ['sys-devel/gcc[fortran]']
  nixos: [gfortran]
  ubuntu: [gfortran]
ghc:
  arch: [ghc]
  debian: [ghc]
  fedora: [ghc]
  gentoo: [dev-lang/ghc]
  nixos: [ghc]
  ubuntu: [ghc]
gifsicle:
  arch: [gifsicle]
  debian: [gifsicle]
  fedora: [gifsicle]
  gentoo: [media-gfx/gifsicle]
  nixos: [gifsicle]
  ubuntu: [gifsicle]
gimp:
  arch: [gimp]
  debian: [gimp]
  fedora: [gimp]
  gentoo: [media-gfx/gimp]
  nixos: [gimp]
  ubuntu: [gimp]
git:
  alpine: [git]
  arch: [git]
  debian: [git]
  fedora: [git]
  freebsd: [git]
  gentoo: [dev-vcs/git]
  macports: [git-core]
  nixos: [git]
  openembedded: [git@openembedded-core]
  opensuse: [git-core]
  rhel: [git]
  ubuntu: [git]
git-lfs:
  alpine: [git-lfs]
  arch: [git-lfs]
  debian:
    '*': [git-lfs]
    stretch: null
  fedora: [git-lfs]
  freebsd: [git-lfs]
  gentoo: [dev-vcs/git-lfs]
  macports: [git-lfs]
  nixos: [git-lfs]
  opensuse: [git-lfs]
  rhel: [git-lfs]
  ubuntu: [git-lfs]
gitg:
  arch: [gitg]
  debian: [gitg]
  fedora: [gitg]
  gentoo: [dev-vcs/gitg]
  nixos: [gitg]
  ubuntu: [gitg]
gitk:
  arch: [git]
  debian: [gitk]
  fedora: [gitk]
  nixos: [gitFull]
  ubuntu: [gitk]
gksu:
  debian: [gksu]
  gentoo: [x11-libs/gksu]
  nixos: [gksu]
  ubuntu: [gksu]
glc:
  arch: [glc]
  gentoo: [media-libs/quesoglc]
  nixos: [quesoglc]
glpk:
  arch: [glpk]
  debian: [libglpk-dev]
  fedora: [glpk-devel]
  gentoo: [sci-mathematics/glpk]
  nixos: [glpk]
  rhel: [glpk-devel]
  ubuntu: [libglpk-dev]
glslang-dev:
  alpine: [glslang-dev]
  arch: [glslang]
  debian: [glslang-dev]
  fedora: [glslang-devel]
  gentoo: [dev-util/glslang]
  nixos: [glslang]
  opensuse: [glslang-devel]
  rhel:
    '*': [glslang-devel]
    '8': null
  ubuntu: [glslang-dev]
glslc:
  arch: [shaderc]
  debian:
    '*': [glslc]
    bullseye: null
  fedora: [glslc]
  gentoo: [media-libs/shaderc]
  nixos: [shaderc]
  rhel:
    '*': [glslc]
    '8': null
  ubuntu:
    '*': [glslc]
    focal: null
    jammy: null
glut:
  arch: [freeglut]
  debian: [freeglut3-dev]
  fedora: [freeglut-devel]
  gentoo: [media-libs/freeglut]
  macports: [freeglut]
  nixos: [freeglut]
  openembedded: [freeglut@meta-oe]
  opensuse: [freeglut-devel]
  rhel: [freeglut-devel]
  ubuntu: [freeglut3-dev]
gnat:
  debian: [gnat]
  nixos: [gnat]
  ubuntu: [gnat]
gnome-terminal:
  alpine: [gnome-terminal]
  arch: [gnome-terminal]
  debian: [gnome-terminal]
  fedora: [gnome-terminal]
  freebsd: [gnome-terminal]
  gentoo: [x11-terms/gnome-terminal]
  nixos: [gnome.gnome-terminal]
  openembedded: [gnome-terminal@meta-gnome]
  opensuse: [gnome-terminal]
  rhel: [gnome-terminal]
  ubuntu: [gnome-terminal]
gnuplot:
  arch: [gnuplot]
  debian: [gnuplot]
  fedora: [gnuplot]
  gentoo: [sci-visualization/gnuplot]
  nixos: [gnuplot]
  openembedded: [gnuplot@meta-oe]
  ubuntu: [gnuplot]
gnuplot-iostream:
  debian: [libgnuplot-iostream-dev]
  ubuntu: [libgnuplot-iostream-dev]
gnuplot-x11:
  debian: [gnuplot-x11]
  ubuntu: [gnuplot-x11]
golang-go:
  arch: [go]
  debian: [golang-go]
  fedora: [golang-bin]
  gentoo: [dev-lang/go]
  nixos: [go]
  ubuntu: [golang-go]
google-mock:
  alpine: [gmock]
  arch: [gtest]
  debian: [google-mock]
  fedora: [gmock-devel]
  freebsd: [googletest]
  gentoo: [dev-cpp/gtest]
  nixos: [gtest]
  openembedded: [gtest@meta-oe]
  opensuse: [gmock]
  osx:
    homebrew:
      packages: [googletest]
  rhel: [gmock-devel]
  ubuntu: [google-mock]
gpac:
  arch: [gpac]
  debian: [gpac]
  fedora: [gpac]
  gentoo: [media-video/gpac]
  nixos: [gpac]
  osx:
    homebrew:
      packages: [gpac]
  ubuntu: [gpac]
gperf:
  arch: [gperf]
  debian: [gperf]
  fedora: [gperf]
  gentoo: [dev-util/gperf]
  nixos: [gperf]
  osx:
    homebrew:
      packages: [gperf]
  rhel: [gperf]
  ubuntu: [gperf]
gperftools:
  arch: [gperftools]
  debian: [google-perftools, libgoogle-perftools-dev]
  fedora: [gperftools, gperftools-devel]
  gentoo: [dev-util/gperf]
  nixos: [gperftools]
  openembedded: [gperftools@meta-oe]
  ubuntu: [google-perftools, libgoogle-perftools-dev]
gpg-agent:
  arch: [gnupg]
  debian:
    '*': [gpg-agent]
  ubuntu:
    '*': [gpg-agent]
gphoto2:
  arch: [gphoto2]
  debian: [gphoto2]
  fedora: [gphoto2]
  gentoo: [media-gfx/gphoto2]
  nixos: [gphoto2]
  openembedded: [gphoto2@meta-oe]
  ubuntu: [gphoto2]
gprbuild:
  debian: [gprbuild]
  fedora: [gprbuild]
  ubuntu: [gprbuild]
gpsd:
  arch: [gpsd]
  debian: [gpsd]
  fedora: [gpsd]
  gentoo: [sci-geosciences/gpsd]
  nixos: [gpsd]
  openembedded: [gpsd@meta-oe]
  ubuntu: [gpsd]
gradle:
  arch: [gradle]
  debian:
    buster: [gradle]
    stretch: [gradle]
  gentoo: [dev-java/gradle-bin]
  nixos: [gradle]
  ubuntu: [gradle]
graphicsmagick:
  arch: [graphicsmagick]
  debian: [libgraphicsmagick++1-dev, graphicsmagick-libmagick-dev-compat]
  fedora: [GraphicsMagick-c++-devel]
  gentoo: [media-gfx/graphicsmagick]
  macports: [GraphicsMagick]
  nixos: [graphicsmagick]
  openembedded: [graphicsmagick@meta-ros2]
  rhel: [GraphicsMagick-c++-devel]
  ubuntu:
    '*': [libgraphicsmagick++1-dev]
    jammy: [libgraphicsmagick++1-dev, graphicsmagick-libmagick-dev-compat]
    noble: [libgraphicsmagick++1-dev, graphicsmagick-libmagick-dev-compat]
graphviz:
  alpine: [graphviz]
  arch: [graphviz]
  debian: [graphviz]
  fedora: [graphviz]
  freebsd: [graphviz]
  gentoo: [media-gfx/graphviz]
  macports: [graphviz]
  nixos: [graphviz]
  openembedded: [graphviz@meta-oe]
  opensuse: [graphviz]
  rhel: [graphviz]
  slackware: [graphviz]
  ubuntu: [graphviz]
graphviz-dev:
  arch: [graphviz]
  debian: [libgraphviz-dev]
  fedora: [graphviz-devel]
  nixos: [graphviz]
  openembedded: [graphviz@meta-oe]
  rhel: [graphviz-devel]
  ubuntu: [libgraphviz-dev]
gringo:
  debian: [gringo]
  nixos: [gringo]
  ubuntu: [gringo]
gstreamer0.10-plugins-good:
  debian:
    wheezy: [gstreamer0.10-plugins-good]
  gentoo: ['media-libs/gst-plugins-good:0.10']
  ubuntu: [gstreamer0.10-plugins-good]
gstreamer0.10-plugins-ugly:
  debian:
    wheezy: [gstreamer0.10-plugins-ugly]
  gentoo: ['media-libs/gst-plugins-ugly:0.10']
gstreamer0.10-pocketsphinx:
  debian:
  fedora: [pocketsphinx-plugin]
  gentoo: [app-accessibility/pocketsphinx]
  ubuntu: [gstreamer0.10-pocketsphinx]
gstreamer1.0:
  arch: [gstreamer]
  debian: [gstreamer1.0-tools, libgstreamer1.0-0, gir1.2-gstreamer-1.0]
  fedora: [gstreamer1]
  gentoo: ['media-libs/gstreamer:1.0']
  nixos: [gst_all_1.gstreamer]
  openembedded: [gstreamer1.0@openembedded-core]
  opensuse: [gstreamer]
  rhel: [gstreamer1]
  ubuntu: [gstreamer1.0-tools, libgstreamer1.0-0, gir1.2-gstreamer-1.0]
gstreamer1.0-alsa:
  debian: [gstreamer1.0-alsa]
  fedora: [gstreamer1-plugins-base]
  nixos: [gst_all_1.gst-plugins-base]
  openembedded: [gstreamer1.0-plugins-base@openembedded-core]
  rhel: [gstreamer1-plugins-base]
  ubuntu: [gstreamer1.0-alsa]
gstreamer1.0-gl:
  arch: [gst-plugins-base]
  debian:
    '*': [gstreamer1.0-gl]
    stretch: null
  fedora: [gstreamer1-plugins-base]
  nixos: [gst_all_1.gst-plugins-base]
  rhel: [gstreamer1-plugins-base]
  ubuntu:
    '*': [gstreamer1.0-gl]
gstreamer1.0-libav:
  arch: [gst-libav]
  debian: [gstreamer1.0-libav]
  fedora: [gstreamer1-libav]
  gentoo: ['media-plugins/gst-plugins-libav:1.0']
  nixos: [gst_all_1.gst-libav]
  openembedded: [gstreamer1.0-libav@openembedded-core]
  opensuse: [gstreamer-plugins-libav]
  ubuntu: [gstreamer1.0-libav]
gstreamer1.0-nice:
  arch: [libnice]
  debian: [gstreamer1.0-nice]
  fedora: [libnice-gstreamer1]
  gentoo: ['media-plugins/gst-plugins-libnice:1.0']
  nixos: [gst_all_1.gst-plugins-bad]
  openembedded: [gstreamer1.0-plugins-bad@openembedded-core]
  opensuse: [gstreamer-libnice]
  rhel: [libnice-gstreamer1]
  ubuntu: [gstreamer1.0-nice]
gstreamer1.0-plugins-bad:
  arch: [gst-plugins-bad]
  debian: [gstreamer1.0-plugins-bad]
  fedora: [gstreamer1-plugins-bad-free]
  gentoo: ['media-libs/gst-plugins-bad:1.0']
  nixos: [gst_all_1.gst-plugins-bad]
  openembedded: [gstreamer1.0-plugins-bad@openembedded-core]
  opensuse: [gstreamer-plugins-bad]
  rhel: [gstreamer1-plugins-bad-free]
  ubuntu: [gstreamer1.0-plugins-bad]
gstreamer1.0-plugins-base:
  arch: [gst-plugins-base]
  debian: [gstreamer1.0-plugins-base, libgstreamer-plugins-base1.0-0, gir1.2-gst-plugins-base-1.0]
  fedora: [gstreamer1-plugins-base]
  gentoo: ['media-libs/gst-plugins-base:1.0']
  nixos: [gst_all_1.gst-plugins-base]
  openembedded: [gstreamer1.0-plugins-base@openembedded-core]
  opensuse: [gstreamer-plugins-base]
  rhel: [gstreamer1-plugins-base]
  ubuntu: [gstreamer1.0-plugins-base, libgstreamer-plugins-base1.0-0, gir1.2-gst-plugins-base-1.0]
gstreamer1.0-plugins-good:
  arch: [gst-plugins-good]
  debian: [gstreamer1.0-plugins-good]
  fedora: [gstreamer1-plugins-good]
  gentoo: ['media-libs/gst-plugins-good:1.0']
  nixos: [gst_all_1.gst-plugins-good]
  openembedded: [gstreamer1.0-plugins-good@openembedded-core]
  opensuse: [gstreamer-plugins-good]
  rhel: [gstreamer1-plugins-good]
  ubuntu:
    '*': [gstreamer1.0-plugins-good]
    jammy: [gstreamer1.0-plugins-good, libgstreamer-plugins-good1.0-0]
    noble: [gstreamer1.0-plugins-good, libgstreamer-plugins-good1.0-0]
gstreamer1.0-plugins-ugly:
  arch: [gst-plugins-ugly]
  debian: [gstreamer1.0-plugins-ugly]
  fedora: [gstreamer1-plugins-ugly]
  gentoo: ['media-libs/gst-plugins-ugly:1.0']
  nixos: [gst_all_1.gst-plugins-ugly]
  openembedded: [gstreamer1.0-plugins-ugly@openembedded-core]
  opensuse: [gstreamer-plugins-ugly]
  ubuntu: [gstreamer1.0-plugins-ugly]
gstreamer1.0-rtsp:
  debian: [gstreamer1.0-rtsp]
  ubuntu: [gstreamer1.0-rtsp]
gstreamer1.0-tools:
  debian: [gstreamer1.0-tools]
  fedora: [gstreamer1]
  gentoo: ['media-libs/gstreamer:1.0']
  opensuse: [gstreamer-utils]
  ubuntu: [gstreamer1.0-tools]
gstreamer1.0-x:
  arch: [gstreamer]
  debian: [gstreamer1.0-x]
  fedora: [gstreamer1-plugins-base]
  gentoo: ['media-libs/gst-plugins-base:1.0[X,pango]']
  opensuse: [gstreamer]
  ubuntu: [gstreamer1.0-x]
gtest:
  alpine: [gtest-dev, gtest]
  arch: [gtest]
  debian: [libgtest-dev]
  fedora: [gtest-devel]
  freebsd: [googletest]
  gentoo: [dev-cpp/gtest]
  macports: [ros-gtest]
  nixos: [gtest]
  openembedded: [gtest@meta-oe]
  opensuse: [gtest]
  rhel: [gtest-devel]
  slackware: [gtest]
  ubuntu: [libgtest-dev]
gtk-doc-tools:
  arch: [gtk-doc]
  debian: [gtk-doc-tools]
  fedora: [gtk-doc]
  gentoo: [dev-util/gtk-doc]
  nixos: [gtk-doc]
  ubuntu: [gtk-doc-tools]
gtk2:
  arch: [gtk2]
  debian: [libgtk2.0-dev]
  fedora: [gtk2-devel]
  freebsd: [gtk2]
  gentoo: ['x11-libs/gtk+:2']
  macports: [gtk2]
  nixos: [gtk2]
  openembedded: [gtk+@openembedded-core]
  opensuse: [gtk2-devel]
  rhel: [gtk2-devel]
  slackware:
    slackpkg:
      packages: [gtk+2]
  ubuntu: [libgtk2.0-dev]
gtk3:
  arch: [gtk3]
  debian: [libgtk-3-dev]
  fedora: [gtk3-devel]
  freebsd: [gtk3]
  gentoo: ['x11-libs/gtk+:3']
  macports: [gtk3]
  nixos: [gtk3]
  openembedded: [gtk+3@openembedded-core]
  opensuse: [gtk3-devel]
  rhel: [gtk3-devel]
  slackware:
    slackpkg:
      packages: [gtk+3]
  ubuntu: [libgtk-3-dev]
gtk4:
  arch: [gtk4]
  debian: [libgtk-4-dev]
  fedora: [gtk4-devel]
  freebsd: [gtk4]
  gentoo: ['gui-libs/gtk']
  nixos: [gtk4]
  openembedded: [gtk4@openembedded-core]
  rhel:
    '*': [gtk4-devel]
    '8': null
  ubuntu:
    '*': [libgtk-4-dev]
    focal: null
gurumdds-2.6:
  ubuntu:
    bionic: [gurumdds-2.6]
    focal: [gurumdds-2.6]
gurumdds-2.7:
  ubuntu:
    bionic: [gurumdds-2.7]
    focal: [gurumdds-2.7]
gurumdds-2.8:
  ubuntu:
    bionic: [gurumdds-2.8]
    focal: [gurumdds-2.8]
    jammy: [gurumdds-2.8]
gurumdds-3.0:
  ubuntu:
    jammy: [gurumdds-3.0]
gurumdds-3.1:
  ubuntu:
    jammy: [gurumdds-3.1]
gurumdds-3.2:
  ubuntu:
    jammy: [gurumdds-3.2]
    noble: [gurumdds-3.2]
gv:
  debian: [gv]
  fedora: [gv]
  gentoo: [app-text/gv]
  nixos: [gv]
  ubuntu: [gv]
gz-citadel:
  ubuntu:
    focal: [gz-citadel]
gz-cmake2:
  ubuntu:
    focal: [libgz-cmake2-dev]
    jammy: [libgz-cmake2-dev]
gz-cmake3:
  gentoo: ['dev-build/gz-cmake:3']
gz-common3:
  ubuntu:
    focal: [libgz-common3-dev]
gz-common4:
  ubuntu:
    focal: [libgz-common4-dev]
    jammy: [libgz-common4-dev]
gz-common5:
  gentoo: ['sci-libs/gz-common:5']
gz-fortress:
  ubuntu:
    focal: [gz-fortress]
    jammy: [gz-fortress]
gz-fuel-tools4:
  ubuntu:
    focal: [libgz-fuel-tools4-dev]
gz-fuel-tools7:
  ubuntu:
    focal: [libgz-fuel-tools7-dev]
    jammy: [libgz-fuel-tools7-dev]
gz-fuel-tools8:
  gentoo: ['sci-libs/gz-fuel-tools:8']
gz-garden:
  gentoo: [sci-electronics/gz-garden]
gz-gui3:
  ubuntu:
    focal: [libgz-gui3-dev]
gz-gui6:
  ubuntu:
    focal: [libgz-gui6-dev]
    jammy: [libgz-gui6-dev]
gz-gui7:
  gentoo: ['sci-libs/gz-gui:7']
gz-launch2:
  ubuntu:
    focal: [libgz-launch2-dev]
gz-launch5:
  ubuntu:
    focal: [libgz-launch5-dev]
    jammy: [libgz-launch5-dev]
gz-launch6:
  gentoo: ['sci-electronics/gz-launch:6']
gz-math6:
  ubuntu:
    focal: [libgz-math6-dev]
    jammy: [libgz-math6-dev]
gz-math6-eigen3:
  ubuntu:
    focal: [libgz-math6-eigen3-dev]
    jammy: [libgz-math6-eigen3-dev]
gz-math7:
  gentoo: ['sci-libs/gz-math:7']
gz-math7-eigen3:
  gentoo: ['sci-libs/gz-math:7']
gz-msgs5:
  ubuntu:
    focal: [libgz-msgs5-dev]
gz-msgs8:
  ubuntu:
    focal: [libgz-msgs8-dev]
    jammy: [libgz-msgs8-dev]
gz-msgs9:
  gentoo: ['net-libs/gz-msgs:9']
gz-physics2:
  ubuntu:
    focal: [libgz-physics2-dev]
gz-physics5:
  ubuntu:
    focal: [libgz-physics5-dev]
    jammy: [libgz-physics5-dev]
gz-physics6:
  gentoo: ['sci-libs/gz-physics:6']
gz-plugin:
  ubuntu:
    focal: [libgz-plugin-dev]
    jammy: [libgz-plugin-dev]
gz-plugin2:
  gentoo: ['dev-libs/gz-plugin:2']
gz-rendering3:
  ubuntu:
    focal: [libgz-rendering3-dev]
gz-rendering6:
  ubuntu:
    focal: [libgz-rendering6-dev]
    jammy: [libgz-rendering6-dev]
gz-rendering7:
  gentoo: ['media-gfx/gz-rendering:7']
gz-sensors3:
  ubuntu:
    focal: [libgz-sensors3-dev]
gz-sensors6:
  ubuntu:
    focal: [libgz-sensors6-dev]
    jammy: [libgz-sensors6-dev]
gz-sensors7:
  gentoo: ['sci-libs/gz-sensors:7']
gz-sim3:
  ubuntu:
    focal: [libgz-sim3-dev]
gz-sim6:
  ubuntu:
    focal: [libgz-sim6-dev]
    jammy: [libgz-sim6-dev]
gz-sim6-plugins:
  ubuntu:
    focal: [libgz-sim6-plugins]
    jammy: [libgz-sim6-plugins]
gz-sim7:
  gentoo: ['sci-electronics/gz-sim:7']
gz-sim7-plugins:
  gentoo: ['sci-electronics/gz-sim:7']
gz-tools:
  ubuntu:
    focal: [libgz-tools-dev]
    jammy: [libgz-tools-dev]
gz-tools2:
  gentoo: ['sci-electronics/gz-tools:2']
gz-transport11:
  ubuntu:
    focal: [libgz-transport11-dev]
    jammy: [libgz-transport11-dev]
gz-transport12:
  gentoo: ['net-libs/gz-transport:12']
gz-transport8:
  ubuntu:
    focal: [libgz-transport8-dev]
gz-utils1:
  ubuntu:
    focal: [libgz-utils1-dev]
    jammy: [libgz-utils1-dev]
gz-utils1-cli:
  ubuntu:
    focal: [libgz-utils1-cli-dev]
    jammy: [libgz-utils1-cli-dev]
gz-utils2:
  gentoo: ['dev-libs/gz-utils:2']
gz-utils2-cli:
  gentoo: ['dev-libs/gz-utils:2']
haproxy:
  arch: [haproxy]
  debian: [haproxy]
  fedora: [haproxy]
  gentoo: [net-proxy/haproxy]
  nixos: [haproxy]
  ubuntu: [haproxy]
hddtemp:
  arch: [hddtemp]
  debian: [hddtemp]
  fedora: [hddtemp]
  freebsd: [python27]
  gentoo: [app-admin/hddtemp]
  macports: [python27]
  nixos: [hddtemp]
  openembedded: [hddtemp@meta-oe]
  opensuse: [hddtemp]
  rhel: [hddtemp]
  slackware: [hddtemp]
  ubuntu:
    '*': null
    bionic: [hddtemp]
    focal: [hddtemp]
hdf5:
  arch: [hdf5]
  debian: [libhdf5-dev]
  fedora: [hdf5-devel]
  gentoo: [sci-libs/hdf5]
  macports: [hdf5]
  nixos: [hdf5]
  openembedded: [hdf5@meta-oe]
  ubuntu: [libhdf5-dev]
hdf5-tools:
  arch: [hdf5]
  debian: [hdf5-tools]
  fedora: [hdf5]
  gentoo: [sci-libs/hdf5]
  nixos: [hdf5]
  openembedded: [hdf5@meta-oe]
  rhel: [hdf5]
  ubuntu: [hdf5-tools]
hostapd:
  arch: [hostapd]
  debian: [hostapd]
  fedora: [hostapd]
  gentoo: [net-wireless/hostapd]
  nixos: [hostapd]
  openembedded: [hostapd@meta-oe]
  ubuntu: [hostapd]
hostname:
  arch: [inetutils]
  debian: [hostname]
  fedora: [hostname]
  gentoo: [sys-apps/net-tools]
  nixos: [hostname]
  ubuntu: [hostname]
htop:
  arch: [htop]
  debian: [htop]
  fedora: [htop]
  gentoo: [sys-process/htop]
  nixos: [htop]
  openembedded: [htop@meta-oe]
  ubuntu: [htop]
hugin-tools:
  arch: [hugin]
  debian: [hugin-tools]
  fedora: [hugin-base]
  gentoo: [media-gfx/hugin]
  nixos: [hugin]
  ubuntu: [hugin-tools]
i2c-tools:
  arch: [i2c-tools]
  debian: [i2c-tools]
  fedora: [i2c-tools]
  gentoo: [sys-apps/i2c-tools]
  nixos: [i2c-tools]
  opensuse: [i2c-tools]
  rhel: [i2c-tools]
  ubuntu: [i2c-tools]
ifstat:
  debian: [ifstat]
  fedora: [ifstat]
  gentoo: [net-analyzer/ifstat]
  nixos: [ifstat-legacy]
  opensuse: [iproute2]
  ubuntu: [ifstat]
ignition-citadel:
  debian:
    buster: [ignition-citadel]
  ubuntu:
    focal: [ignition-citadel]
ignition-cmake2:
  debian:
    bookworm: [libignition-cmake-dev]
    buster: [libignition-cmake2-dev]
  gentoo: ['dev-build/ignition-cmake:2']
  nixos: [ignition.cmake2]
  ubuntu:
    focal: [libignition-cmake2-dev]
    jammy: [libignition-cmake2-dev]
ignition-common3:
  debian:
    buster: [libignition-common3-dev]
  gentoo: ['sci-libs/ignition-common:3']
  nixos: [ignition.common3]
  ubuntu:
    focal: [libignition-common3-dev]
ignition-common4:
  debian:
    buster: [libignition-common4-dev]
  ubuntu:
    focal: [libignition-common4-dev]
    jammy: [libignition-common4-dev]
ignition-edifice:
  debian:
    buster: [ignition-edifice]
  ubuntu:
    focal: [ignition-edifice]
ignition-fortress:
  debian:
    buster: [ignition-fortress]
  ubuntu:
    focal: [ignition-fortress]
    jammy: [ignition-fortress]
ignition-fuel-tools4:
  debian:
    buster: [libignition-fuel-tools4-dev]
  gentoo: ['sci-libs/ignition-fuel-tools:4']
  nixos: [ignition.fuel-tools4]
  ubuntu:
    focal: [libignition-fuel-tools4-dev]
ignition-fuel-tools6:
  debian:
    buster: [libignition-fuel-tools6-dev]
  ubuntu:
    focal: [libignition-fuel-tools6-dev]
ignition-fuel-tools7:
  debian:
    buster: [libignition-fuel-tools7-dev]
  ubuntu:
    focal: [libignition-fuel-tools7-dev]
    jammy: [libignition-fuel-tools7-dev]
ignition-gazebo3:
  debian:
    buster: [libignition-gazebo3-dev]
  ubuntu:
    focal: [libignition-gazebo3-dev]
ignition-gazebo5:
  debian:
    buster: [libignition-gazebo5-dev]
  ubuntu:
    focal: [libignition-gazebo5-dev]
ignition-gazebo5-plugins:
  debian:
    buster: [libignition-gazebo5-plugins]
  ubuntu:
    focal: [libignition-gazebo5-plugins]
ignition-gazebo6:
  debian:
    buster: [libignition-gazebo6-dev]
  ubuntu:
    focal: [libignition-gazebo6-dev]
    jammy: [libignition-gazebo6-dev]
ignition-gazebo6-plugins:
  debian:
    buster: [libignition-gazebo6-plugins]
  ubuntu:
    focal: [libignition-gazebo6-plugins]
    jammy: [libignition-gazebo6-plugins]
ignition-gui3:
  debian:
    buster: [libignition-gui3-dev]
  ubuntu:
    focal: [libignition-gui3-dev]
ignition-gui5:
  debian:
    buster: [libignition-gui5-dev]
  ubuntu:
    focal: [libignition-gui5-dev]
ignition-gui6:
  debian:
    buster: [libignition-gui6-dev]
  ubuntu:
    focal: [libignition-gui6-dev]
    jammy: [libignition-gui6-dev]
ignition-launch2:
  debian:
    buster: [libignition-launch2-dev]
  ubuntu:
    focal: [libignition-launch2-dev]
ignition-launch4:
  debian:
    buster: [libignition-launch4-dev]
  ubuntu:
    focal: [libignition-launch4-dev]
ignition-launch5:
  debian:
    buster: [libignition-launch5-dev]
  ubuntu:
    focal: [libignition-launch5-dev]
    jammy: [libignition-launch5-dev]
ignition-math6:
  debian:
    bookworm: [libignition-math-dev]
    buster: [libignition-math6-dev]
  gentoo: ['sci-libs/ignition-math:6']
  nixos: [ignition.math6]
  ubuntu:
    focal: [libignition-math6-dev]
    jammy: [libignition-math6-dev]
ignition-math6-eigen3:
  debian:
    buster: [libignition-math6-eigen3-dev]
  gentoo: ['sci-libs/ignition-math:6']
  nixos: [ignition.math6]
  ubuntu:
    focal: [libignition-math6-eigen3-dev]
    jammy: [libignition-math6-eigen3-dev]
ignition-msgs5:
  debian:
    buster: [libignition-msgs5-dev]
  nixos: [ignition.msgs5]
  ubuntu:
    focal: [libignition-msgs5-dev]
ignition-msgs7:
  debian:
    buster: [libignition-msgs7-dev]
  ubuntu:
    focal: [libignition-msgs7-dev]
ignition-msgs8:
  debian:
    buster: [libignition-msgs8-dev]
  nixos: [ignition.msgs8]
  ubuntu:
    focal: [libignition-msgs8-dev]
    jammy: [libignition-msgs8-dev]
ignition-physics2:
  debian:
    buster: [libignition-physics2-dev]
  ubuntu:
    focal: [libignition-physics2-dev]
ignition-physics4:
  debian:
    buster: [libignition-physics4-dev]
  ubuntu:
    focal: [libignition-physics4-dev]
ignition-physics5:
  debian:
    buster: [libignition-physics5-dev]
  ubuntu:
    focal: [libignition-physics5-dev]
    jammy: [libignition-physics5-dev]
ignition-plugin:
  debian:
    buster: [libignition-plugin-dev]
  ubuntu:
    focal: [libignition-plugin-dev]
    jammy: [libignition-plugin-dev]
ignition-rendering3:
  debian:
    buster: [libignition-rendering3-dev]
  ubuntu:
    focal: [libignition-rendering3-dev]
ignition-rendering5:
  debian:
    buster: [libignition-rendering5-dev]
  ubuntu:
    focal: [libignition-rendering5-dev]
ignition-rendering6:
  debian:
    buster: [libignition-rendering6-dev]
  ubuntu:
    focal: [libignition-rendering6-dev]
    jammy: [libignition-rendering6-dev]
ignition-sensors3:
  debian:
    buster: [libignition-sensors3-dev]
  ubuntu:
    focal: [libignition-sensors3-dev]
ignition-sensors5:
  debian:
    buster: [libignition-sensors5-dev]
  ubuntu:
    focal: [libignition-sensors5-dev]
ignition-sensors6:
  debian:
    buster: [libignition-sensors6-dev]
  ubuntu:
    focal: [libignition-sensors6-dev]
    jammy: [libignition-sensors6-dev]
ignition-tools:
  debian:
    buster: [libignition-tools-dev]
  nixos: [ignition.tools]
  ubuntu:
    focal: [libignition-tools-dev]
    jammy: [libignition-tools-dev]
ignition-transport10:
  debian:
    buster: [libignition-transport10-dev]
  ubuntu:
    focal: [libignition-transport10-dev]
ignition-transport11:
  debian:
    buster: [libignition-transport11-dev]
  nixos: [ignition.transport11]
  ubuntu:
    focal: [libignition-transport11-dev]
    jammy: [libignition-transport11-dev]
ignition-transport8:
  debian:
    buster: [libignition-transport8-dev]
  nixos: [ignition.transport8]
  ubuntu:
    focal: [libignition-transport8-dev]
ignition-utils1:
  debian:
    buster: [libignition-utils1-dev]
  ubuntu:
    focal: [libignition-utils1-dev]
    jammy: [libignition-utils1-dev]
ignition-utils1-cli:
  debian:
    buster: [libignition-utils1-cli-dev]
  ubuntu:
    focal: [libignition-utils1-cli-dev]
    jammy: [libignition-utils1-cli-dev]
imagemagick:
  arch: [imagemagick]
  debian: [imagemagick]
  fedora: [ImageMagick]
  gentoo: [virtual/imagemagick-tools]
  nixos: [imagemagick]
  openembedded: [imagemagick@meta-oe]
  ubuntu: [imagemagick]
intel-opencl-icd:
  arch: [intel-compute-runtime]
  debian:
    '*': [intel-opencl-icd]
    buster: null
  ubuntu:
    '*': [intel-opencl-icd]
    bionic: null
intltool:
  arch: [intltool]
  debian: [intltool]
  fedora: [intltool]
  freebsd: [intltool]
  gentoo: [dev-util/intltool]
  nixos: [intltool]
  openembedded: [intltool@openembedded-core]
  opensuse: [intltool]
  ubuntu: [intltool]
inxi:
  arch: [inxi]
  debian: [inxi]
  fedora: [inxi]
  gentoo: [sys-apps/inxi]
  nixos: [inxi]
  opensuse: [inxi]
  osx:
    homebrew:
      packages: [inxi]
  rhel: [inxi]
  ubuntu: [inxi]
iperf:
  arch: [iperf]
  debian: [iperf]
  fedora: [iperf]
  gentoo: [net-misc/iperf]
  nixos: [iperf]
  ubuntu: [iperf]
ipmitool:
  arch: [ipmitool]
  debian: [ipmitool]
  fedora: [ipmitool]
  gentoo: [sys-apps/ipmitool]
  nixos: [ipmitool]
  openembedded: [ipmitool@meta-oe]
  ubuntu: [ipmitool]
iproute2:
  arch: [iproute2]
  debian: [iproute2]
  fedora: [iproute]
  gentoo: [sys-apps/iproute2]
  nixos: [iproute2]
  openembedded: [iproute2@openembedded-core]
  opensuse: [iproute2]
  ubuntu: [iproute2]
iputils-ping:
  arch: [iputils]
  debian: [iputils-ping]
  fedora: [iputils]
  nixos: [unixtools.ping]
  ubuntu: [iputils-ping]
iw:
  alpine: [iw]
  arch: [iw]
  debian: [iw]
  fedora: [iw]
  gentoo: [net-wireless/iw]
  nixos: [iw]
  opensuse: [iw]
  rhel: [iw]
  ubuntu: [iw]
iwyu:
  debian: [iwyu]
  fedora: [iwyu]
  nixos: [include-what-you-use]
  ubuntu: [iwyu]
jack:
  arch: [jack2]
  debian: [libjack-jackd2-dev]
  fedora: [jack-audio-connection-kit-devel]
  gentoo: [virtual/jack]
  nixos: [jack2]
  openembedded: [jack@meta-oe]
  ubuntu: [libjack-jackd2-dev]
jasper:
  arch: [jasper]
  debian:
    wheezy: [libjasper-dev]
  fedora: [jasper-devel]
  freebsd: [jasper]
  gentoo: [media-libs/jasper]
  macports: [jasper]
  nixos: [jasper]
  openembedded: [jasper@meta-oe]
  opensuse: [libjasper-devel]
  rhel: [jasper-devel]
  slackware:
    slackpkg:
      packages: [jasper]
java:
  alpine: [openjdk8-jre]
  arch: [jdk-openjdk]
  debian:
    '*': [default-jdk]
    wheezy: [openjdk-7-jdk]
  fedora: [java]
  freebsd: [openjdk6]
  gentoo: [virtual/jdk]
  nixos: [openjdk]
  rhel: [java]
  ubuntu: [default-jdk]
joystick:
  arch: [linuxconsole]
  debian: [joystick]
  fedora: [linuxconsoletools]
  gentoo: [games-util/joystick]
  nixos: [linuxConsoleTools]
  openembedded: [joystick@meta-ros-common]
  opensuse: [input-utils]
  rhel: [joystick]
  ubuntu: [joystick]
jq:
  arch: [jq]
  debian: [jq]
  fedora: [jq]
  gentoo: [app-misc/jq]
  nixos: [jq]
  openembedded: [jq@meta-oe]
  rhel: [jq]
  ubuntu: [jq]
jskeus:
  debian: [jskeus]
  ubuntu:
    jammy: [jskeus]
jskeus-dev:
  debian: [jskeus-dev]
  ubuntu:
    jammy: [jskeus-dev]
julius-voxforge:
  fedora: [julius-voxforge]
  ubuntu: [julius-voxforge]
jython:
  arch: [jython]
  debian: [jython]
  gentoo: [dev-java/jython]
  nixos: [jython]
  ubuntu: [jython]
kakasi:
  arch: [kakasi]
  debian: [kakasi]
  fedora: [kakasi]
  gentoo: [app-i18n/kakasi]
  nixos: [kakasi]
  ubuntu: [kakasi]
kate:
  arch: [kate]
  debian: [kate]
  fedora: [kate]
  gentoo: [kde-apps/kate]
  nixos: [plasma5Packages.kate]
  ubuntu: [kate]
kgraphviewer:
  arch: [kgraphviewer]
  debian: [kgraphviewer]
  fedora: [kgraphviewer]
  gentoo: [media-gfx/kgraphviewer]
  nixos: [kgraphviewer]
  ubuntu: [kgraphviewer]
konsole:
  arch: [konsole]
  debian: [konsole]
  fedora: [konsole]
  gentoo: [kde-apps/konsole]
  nixos: [plasma5Packages.konsole]
  ubuntu: [konsole]
language-pack-de:
  debian: null
  fedora: [glibc-langpack-de]
  rhel: [glibc-langpack-de]
  ubuntu: [language-pack-de]
language-pack-en:
  debian: []
  fedora: [glibc-langpack-en]
  nixos: []
  rhel: [glibc-langpack-en]
  ubuntu: [language-pack-en]
lcov:
  arch: [lcov]
  debian: [lcov]
  fedora: [lcov]
  gentoo: [dev-util/lcov]
  nixos: [lcov]
  openembedded: [lcov@meta-oe]
  opensuse: [lcov]
  rhel: [lcov]
  ubuntu: [lcov]
lensfun:
  alpine: [lensfun]
  arch: [lensfun]
  debian: [liblensfun1]
  fedora: [lensfun]
  gentoo: [media-libs/lensfun]
  nixos: [lensfun]
  opensuse: [liblensfun1]
  rhel: [lensfun]
  ubuntu: [liblensfun1]
lensfun-dev:
  alpine: [lensfun-dev]
  arch: [lensfun]
  debian: [liblensfun-dev]
  fedora: [lensfun-devel]
  gentoo: [media-libs/lensfun]
  nixos: [lensfun]
  opensuse: [lensfun-devel]
  rhel: [lensfun-devel]
  ubuntu: [liblensfun-dev]
leveldb:
  arch: [leveldb]
  debian: [libleveldb-dev]
  fedora: [leveldb-devel]
  gentoo: [dev-libs/leveldb]
  nixos: [leveldb]
  openembedded: [leveldb@meta-oe]
  rhel: [leveldb-devel]
  ubuntu: [libleveldb-dev]
lib32asound2:
  debian:
    '*': [libasound2t64]
    bookworm: [libasound2]
  fedora: ['alsa-lib(%{__isa_name}-32)', alsa-lib]
  gentoo: [media-libs/alsa-lib]
  ubuntu:
    '*': [libasound2t64]
    focal: [libasound2]
    jammy: [libasound2]
libabsl-dev:
  arch: [abseil-cpp]
  debian:
    '*': [libabsl-dev]
    buster: null
  fedora: [abseil-cpp-devel]
  gentoo: [dev-cpp/abseil-cpp]
  nixos: [abseil-cpp]
  openembedded: [abseil-cpp@meta-oe]
  rhel:
    '*': [abseil-cpp-devel]
    '7': null
  ubuntu:
    '*': [libabsl-dev]
    bionic: null
    focal: null
libadolc-dev:
  debian: [libadolc-dev]
  gentoo: [sci-libs/adolc]
  nixos: [adolc]
  opensuse: [adolc-devel]
  ubuntu: [libadolc-dev]
libadwaita-dev:
  debian: [libadwaita-1-dev]
  fedora: [libadwaita-devel]
  gentoo: ['gui-libs/libadwaita']
  nixos: [libadwaita]
  openembedded: [libadwaita@openembedded-core]
  rhel:
    '*': [libadwaita-devel]
    '8': null
  ubuntu:
    '*': [libadwaita-1-dev]
    focal: null
libaio-dev:
  alpine: [libaio-dev]
  arch: [libaio]
  debian: [libaio-dev]
  fedora: [libaio-devel]
  gentoo: [dev-libs/libaio]
  opensuse: [libaio]
  osx:
    homebrew:
      packages: [libaio]
  rhel: [libaio-devel]
  ubuntu: [libaio-dev]
libalglib-dev:
  arch: [alglib]
  debian: [libalglib-dev]
  fedora: [alglib-devel]
  gentoo: [sci-libs/alglib]
  nixos: [alglib]
  ubuntu: [libalglib-dev]
libann-dev:
  debian: [libann-dev]
  fedora: [ann-devel]
  ubuntu: [libann-dev]
libao-dev:
  alpine: [libao-dev]
  arch: [libao]
  debian: [libao-dev]
  fedora: [libao-devel]
  openembedded: [libao@meta-multimedia]
  opensuse: [libao-devel]
  rhel: [libao-devel]
  ubuntu: [libao-dev]
libapache2-mod-python:
  debian: [libapache2-mod-python]
  gentoo: [www-apache/mod_python]
  ubuntu: [libapache2-mod-python]
libargparse-dev:
  arch: [argparse]
  debian:
    '*': [libargparse-dev]
    bookworm: null
  fedora: [argparse-devel]
  gentoo: [dev-cpp/argparse]
  nixos: [argparse]
  ubuntu:
    '*': [libargparse-dev]
    focal: null
    jammy: null
libargtable2-dev:
  arch: [argtable]
  debian: [libargtable2-dev]
  fedora: [argtable-devel]
  gentoo: [=dev-libs/argtable-2*]
  ubuntu: [libargtable2-dev]
libaria:
  debian:
    '*': [libaria-dev]
    wheezy:
      source:
        md5sum: 589c387995beb951edd9c77f33cb2286
        uri: https://raw.github.com/amor-ros-pkg/rosaria/master/libaria.rdmanifest
  ubuntu:
    '*': [libaria-dev]
libasound2-dev:
  arch: [alsa-lib]
  debian: [libasound2-dev]
  fedora: [alsa-lib]
  gentoo: [media-libs/alsa-lib]
  nixos: [alsa-lib]
  openembedded: [alsa-lib@openembedded-core]
  ubuntu: [libasound2-dev]
libatomic:
  alpine: [libatomic]
  arch: [gcc-libs]
  debian: [libatomic1]
  fedora: [libatomic]
  gentoo: [sys-devel/gcc]
  nixos: []
  openembedded: [gcc-runtime@openembedded-core]
  osx:
    homebrew:
      packages: [libatomic_ops]
  rhel: [libatomic]
  ubuntu: [libatomic1]
libav:
  arch: [ffmpeg]
  debian: [libav-tools]
  fedora: []
  gentoo: [virtual/ffmpeg]
  nixos: [libav]
  openembedded: [ffmpeg@openembedded-core]
  ubuntu:
    '*': null
libavahi-client-dev:
  arch: [avahi]
  debian: [libavahi-client-dev]
  fedora: [avahi-devel]
  gentoo: [net-dns/avahi]
  nixos: [avahi]
  rhel: [avahi-devel]
  ubuntu: [libavahi-client-dev]
libavahi-core-dev:
  arch: [avahi]
  debian: [libavahi-core-dev]
  fedora: [avahi-devel]
  gentoo: [net-dns/avahi]
  nixos: [avahi]
  rhel: [avahi-devel]
  ubuntu: [libavahi-core-dev]
libavdevice-dev:
  arch: [ffmpeg]
  debian: [libavdevice-dev]
  fedora: [libavdevice-free-devel]
  nixos: [ffmpeg]
  openembedded: [ffmpeg@openembedded-core]
  rhel:
    '*': [libavdevice-free-devel]
    '8': null
  ubuntu: [libavdevice-dev]
libb64-dev:
  arch: [libb64]
  debian: [libb64-dev]
  fedora: [libb64-devel]
  gentoo: [libb64]
  nixos: [libb64]
  openembedded: [libb64@meta-oe]
  ubuntu: [libb64-dev]
libbackward-cpp-dev:
  debian: [libbackward-cpp-dev]
  openembedded: [backward-cpp@meta-ros-common]
  opensuse: [backward-cpp]
  ubuntu:
    '*': [libbackward-cpp-dev]
    bionic: null
libbdd-dev:
  arch: [buddy]
  debian: [libbdd-dev]
  gentoo: [sci-libs/buddy]
  ubuntu: [libbdd-dev]
libbison-dev:
  arch: [bison]
  debian: [libbison-dev]
  fedora: [bison-devel]
  gentoo: [sys-devel/bison]
  nixos: [bison]
  rhel: [bison-devel]
libblas-dev:
  arch: [cblas]
  debian: [libblas-dev]
  fedora: [blas-devel]
  gentoo: [virtual/blas]
  nixos: [blas]
  openembedded: [openblas@meta-ros-common]
  rhel: [blas-devel]
  ubuntu: [libblas-dev]
libblosc-dev:
  alpine: [blosc-dev]
  arch: [blosc]
  debian: [libblosc-dev]
  fedora: [blosc-devel]
  nixos: [c-blosc]
  opensuse: [blosc-devel]
  rhel: [blosc-devel]
  ubuntu: [libblosc-dev]
libbluetooth:
  arch: [bluez]
  debian: [libbluetooth3]
  fedora: [bluez-libs]
  gentoo: [net-wireless/bluez-libs]
  nixos: [bluez]
  openembedded: [bluez5@openembedded-core]
  rhel: [bluez-libs]
  ubuntu: [libbluetooth3]
libbluetooth-dev:
  arch: [bluez]
  debian: [libbluetooth-dev]
  fedora: [bluez-libs-devel]
  gentoo: [net-wireless/bluez-libs]
  nixos: [bluez]
  openembedded: [bluez5@openembedded-core]
  rhel: [bluez-libs-devel]
  ubuntu: [libbluetooth-dev]
libboost-atomic:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-atomic1.74.0]
    bullseye: [libboost-atomic1.74.0]
    buster: [libboost-atomic1.67.0]
    trixie: [libboost-atomic1.83.0]
  fedora: [boost-atomic]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_atomic1_66_0]
  rhel: [boost-atomic]
  ubuntu:
    bionic: [libboost-atomic1.65.1]
    focal: [libboost-atomic1.71.0]
    jammy: [libboost-atomic1.74.0]
    noble: [libboost-atomic1.83.0]
    resolute: [libboost-atomic1.83.0]
libboost-atomic-dev:
  arch: [boost]
  debian: [libboost-atomic-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_atomic1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-atomic-dev]
libboost-chrono:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-chrono1.74.0]
    bullseye: [libboost-chrono1.74.0]
    buster: [libboost-chrono1.67.0]
    trixie: [libboost-chrono1.83.0t64]
  fedora: [boost-chrono]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_chrono1_66_0]
  rhel: [boost-chrono]
  ubuntu:
    bionic: [libboost-chrono1.65.1]
    focal: [libboost-chrono1.71.0]
    jammy: [libboost-chrono1.74.0]
    noble: [libboost-chrono1.83.0t64]
    resolute: [libboost-chrono1.83.0t64]
libboost-chrono-dev:
  arch: [boost]
  debian: [libboost-chrono-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_chrono1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-chrono-dev]
libboost-coroutine:
  alpine: [boost-dev]
  arch: [boost-libs]
  debian:
    bookworm: [libboost-coroutine1.74.0]
    bullseye: [libboost-coroutine1.74.0]
    buster: [libboost-coroutine1.67.0]
  fedora: [boost-coroutine]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_coroutine1_66_0]
  rhel:
    '*': [boost-coroutine]
    '7': null
  ubuntu:
    bionic: [libboost-coroutine1.65.1]
    focal: [libboost-coroutine1.71.0]
    jammy: [libboost-coroutine1.74.0]
    noble: [libboost-coroutine1.83.0]
libboost-coroutine-dev:
  alpine: [boost-dev]
  arch: [boost]
  debian: [libboost-coroutine-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_coroutine1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-coroutine-dev]
libboost-date-time:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-date-time1.74.0]
    bullseye: [libboost-date-time1.74.0]
    buster: [libboost-date-time1.67.0]
    trixie: [libboost-date-time1.83.0]
  fedora: [boost-date-time]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_date_time1_66_0]
  rhel: [boost-date-time]
  ubuntu:
    bionic: [libboost-date-time1.65.1]
    focal: [libboost-date-time1.71.0]
    jammy: [libboost-date-time1.74.0]
    noble: [libboost-date-time1.83.0]
    resolute: [libboost-date-time1.83.0]
libboost-date-time-dev:
  arch: [boost]
  debian: [libboost-date-time-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_date_time1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-date-time-dev]
libboost-dev:
  arch: [boost]
  debian: [libboost-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_headers1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-dev]
libboost-filesystem:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-filesystem1.74.0]
    bullseye: [libboost-filesystem1.74.0]
    buster: [libboost-filesystem1.67.0]
    trixie: [libboost-filesystem1.83.0]
  fedora: [boost-filesystem]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_filesystem1_66_0]
  rhel: [boost-filesystem]
  ubuntu:
    bionic: [libboost-filesystem1.65.1]
    focal: [libboost-filesystem1.71.0]
    jammy: [libboost-filesystem1.74.0]
    noble: [libboost-filesystem1.83.0]
    resolute: [libboost-filesystem1.83.0]
libboost-filesystem-dev:
  arch: [boost]
  debian: [libboost-filesystem-dev]
  fedora: [boost-devel]
  gentoo: ['dev-libs/boost[python]']
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_filesystem1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-filesystem-dev]
libboost-iostreams:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-iostreams1.74.0]
    bullseye: [libboost-iostreams1.74.0]
    buster: [libboost-iostreams1.67.0]
  fedora: [boost-iostreams]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_iostreams1_66_0]
  rhel: [boost-iostreams]
  ubuntu:
    bionic: [libboost-iostreams1.65.1]
    focal: [libboost-iostreams1.71.0]
    jammy: [libboost-iostreams1.74.0]
    noble: [libboost-iostreams1.83.0]
libboost-iostreams-dev:
  arch: [boost]
  debian: [libboost-iostreams-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_iostreams1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-iostreams-dev]
libboost-math:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-math1.74.0]
    bullseye: [libboost-math1.74.0]
    buster: [libboost-math1.67.0]
  fedora: [boost-math]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  opensuse: [libboost_math1_66_0]
  rhel: [boost-math]
  ubuntu:
    bionic: [libboost-math1.65.1]
    focal: [libboost-math1.71.0]
    jammy: [libboost-math1.74.0]
    noble: [libboost-math1.83.0]
libboost-math-dev:
  arch: [boost]
  debian: [libboost-math-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  opensuse: [libboost_math1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-math-dev]
libboost-numpy-dev:
  arch: [boost]
  debian: [libboost-numpy-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  opensuse: [libboost_numpy-py2_7-1_66_0, libboost_numpy-py3-1_66_0]
  rhel: [boost-devel]
  ubuntu: [libboost-numpy-dev]
libboost-program-options:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-program-options1.74.0]
    bullseye: [libboost-program-options1.74.0]
    buster: [libboost-program-options1.67.0]
    trixie: [libboost-program-options1.83.0]
  fedora: [boost-program-options]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_program_options1_66_0]
  rhel: [boost-program-options]
  ubuntu:
    bionic: [libboost-program-options1.65.1]
    focal: [libboost-program-options1.71.0]
    jammy: [libboost-program-options1.74.0]
    noble: [libboost-program-options1.83.0]
    resolute: [libboost-program-options1.83.0]
libboost-program-options-dev:
  arch: [boost]
  debian: [libboost-program-options-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_program_options1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-program-options-dev]
libboost-python:
  alpine: [boost-python2]
  arch: [boost-libs]
  debian:
    bookworm: [libboost-python1.74.0]
    bullseye: [libboost-python1.74.0]
    buster: [libboost-python1.67.0]
    trixie: [libboost-python1.83.0]
  fedora: [boost-python3]
  gentoo: ['dev-libs/boost[python]']
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_python-py2_7-1_66_0, libboost_python-py3-1_66_0]
  rhel:
    '*': [boost-python3]
    '7': [boost-python, 'boost-python%{python3_pkgversion}']
  ubuntu:
    bionic: [libboost-python1.65.1]
    focal: [libboost-python1.71.0]
    jammy: [libboost-python1.74.0]
    noble: [libboost-python1.83.0]
    resolute: [libboost-python1.83.0]
libboost-python-dev:
  alpine: [boost-python2]
  arch: [boost]
  debian: [libboost-python-dev]
  fedora: [boost-devel]
  gentoo: ['dev-libs/boost[python]']
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_python-py2_7-1_66_0-devel, libboost_python-py3-1_66_0-devel]
  rhel:
    '*': [boost-python3-devel]
    '7': [boost-devel, 'boost-python%{python3_pkgversion}-devel']
  ubuntu: [libboost-python-dev]
libboost-random:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-random1.74.0]
    bullseye: [libboost-random1.74.0]
    buster: [libboost-random1.67.0]
    trixie: [libboost-random1.83.0]
  fedora: [boost-random]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_random1_66_0]
  rhel: [boost-random]
  ubuntu:
    bionic: [libboost-random1.65.1]
    focal: [libboost-random1.71.0]
    jammy: [libboost-random1.74.0]
    noble: [libboost-random1.83.0]
    resolute: [libboost-random1.83.0]
libboost-random-dev:
  arch: [boost]
  debian: [libboost-random-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_random1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-random-dev]
libboost-regex:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-regex1.74.0]
    bullseye: [libboost-regex1.74.0]
    buster: [libboost-regex1.67.0]
    trixie: [libboost-regex1.83.0]
  fedora: [boost-regex]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_regex1_66_0]
  rhel: [boost-regex]
  ubuntu:
    bionic: [libboost-regex1.65.1]
    focal: [libboost-regex1.71.0]
    jammy: [libboost-regex1.74.0]
    noble: [libboost-regex1.83.0]
    resolute: [libboost-regex1.83.0]
libboost-regex-dev:
  arch: [boost]
  debian: [libboost-regex-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_regex1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-regex-dev]
libboost-serialization:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-serialization1.74.0]
    bullseye: [libboost-serialization1.74.0]
    buster: [libboost-serialization1.67.0]
    trixie: [libboost-serialization1.83.0]
  fedora: [boost-serialization]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_serialization1_66_0]
  rhel: [boost-serialization]
  ubuntu:
    bionic: [libboost-serialization1.65.1]
    focal: [libboost-serialization1.71.0]
    jammy: [libboost-serialization1.74.0]
    noble: [libboost-serialization1.83.0]
    resolute: [libboost-serialization1.83.0]
libboost-serialization-dev:
  arch: [boost]
  debian: [libboost-serialization-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_serialization1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-serialization-dev]
libboost-system:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-system1.74.0]
    bullseye: [libboost-system1.74.0]
    buster: [libboost-system1.67.0]
    trixie: [libboost-system1.83.0]
  fedora: [boost-system]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_system1_66_0]
  rhel: [boost-system]
  ubuntu:
    bionic: [libboost-system1.65.1]
    focal: [libboost-system1.71.0]
    jammy: [libboost-system1.74.0]
    noble: [libboost-system1.83.0]
    resolute: [libboost-system1.83.0]
libboost-system-dev:
  arch: [boost]
  debian: [libboost-system-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_system1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-system-dev]
libboost-thread:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-thread1.74.0]
    bullseye: [libboost-thread1.74.0]
    buster: [libboost-thread1.67.0]
    trixie: [libboost-thread1.83.0]
  fedora: [boost-thread]
  gentoo: ['dev-libs/boost[threads]']
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_thread1_66_0]
  rhel: [boost-thread]
  ubuntu:
    bionic: [libboost-thread1.65.1]
    focal: [libboost-thread1.71.0]
    jammy: [libboost-thread1.74.0]
    noble: [libboost-thread1.83.0]
    resolute: [libboost-thread1.83.0]
libboost-thread-dev:
  arch: [boost]
  debian: [libboost-thread-dev]
  fedora: [boost-devel]
  gentoo: ['dev-libs/boost[threads]']
  nixos: [boost]
  openembedded: [boost@openembedded-core]
  opensuse: [libboost_thread1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-thread-dev]
libboost-timer:
  arch: [boost-libs]
  debian:
    bookworm: [libboost-timer1.74.0]
    bullseye: [libboost-timer1.74.0]
    buster: [libboost-timer1.67.0]
  fedora: [boost-timer]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  opensuse: [libboost_timer1_66_0]
  rhel: [boost-timer]
  ubuntu:
    bionic: [libboost-timer1.65.1]
    focal: [libboost-timer1.71.0]
    jammy: [libboost-timer1.74.0]
    noble: [libboost-timer1.83.0]
libboost-timer-dev:
  arch: [boost]
  debian: [libboost-timer-dev]
  fedora: [boost-devel]
  gentoo: [dev-libs/boost]
  nixos: [boost]
  opensuse: [libboost_timer1_66_0-devel]
  rhel: [boost-devel]
  ubuntu: [libboost-timer-dev]
libbsd-dev:
  alpine: [libbsd]
  arch: [libbsd]
  debian: [libbsd-dev]
  fedora: [libbsd-devel]
  gentoo: [dev-libs/libbsd]
  nixos: [libbsd]
  openembedded: [libbsd@openembedded-core]
  osx:
    homebrew:
      packages: [libbsd]
  ubuntu: [libbsd-dev]
libc++-dev:
  alpine: [libc++-dev]
  arch: [libc++]
  debian: [libc++-dev]
  fedora: [libcxx-devel]
  gentoo: [llvm-runtimes/libcxx]
  nixos: [libcxx]
  opensuse: [libc++1]
  osx:
    homebrew:
      packages: [llvm]
  ubuntu: [libc++-dev]
libcairo2-dev:
  arch: [cairo]
  debian: [libcairo2-dev]
  fedora: [cairo-devel]
  gentoo: [x11-libs/cairo]
  nixos: [cairo]
  openembedded: [cairo@openembedded-core]
  opensuse: [cairo-devel]
  rhel: [cairo-devel]
  ubuntu: [libcairo2-dev]
libcap-dev:
  arch: [libcap]
  debian: [libcap-dev]
  fedora: [libcap-devel]
  gentoo: [sys-libs/libcap]
  nixos: [libcap]
  openembedded: [libcap@openembedded-core]
  opensuse: [libcap-devel]
  rhel: [libcap-devel]
  ubuntu: [libcap-dev]
libcap-ng-dev:
  arch: [libcap-ng]
  debian: [libcap-ng-dev]
  fedora: [libcap-ng-devel]
  nixos: [libcap_ng]
  rhel: [libcap-ng-devel]
  ubuntu: [libcap-ng-dev]
libcap-ng0:
  arch: [libcap-ng]
  debian: [libcap-ng0]
  gentoo: [sys-libs/libcap-ng]
  nixos: [libcap_ng]
  ubuntu: [libcap-ng0]
libcap2:
  arch: [libcap]
  debian: [libcap2]
  nixos: [libcap]
  ubuntu: [libcap2]
libcap2-bin:
  arch: [libcap]
  debian: [libcap2-bin]
  fedora: [libcap]
  gentoo: [=sys-libs/libcap-2*]
  nixos: [libcap]
  ubuntu: [libcap2-bin]
libccd-dev:
  debian: [libccd-dev]
  fedora: [libccd-devel]
  gentoo: [sci-libs/libccd]
  nixos: [libccd]
  openembedded: [libccd@meta-ros-common]
  rhel: [libccd-devel]
  ubuntu: [libccd-dev]
libccid:
  alpine: [ccid]
  arch: [ccid]
  debian: [libccid]
  fedora: [pcsc-lite-ccid]
  gentoo: [app-crypt/ccid]
  nixos: [ccid]
  openembedded: [ccid@meta-oe]
  rhel: [pcsc-lite-ccid]
  ubuntu: [libccid]
libcdd-dev:
  arch: [cddlib]
  debian: [libcdd-dev]
  fedora: [cddlib]
  gentoo: [sci-libs/cddlib]
  nixos: [cddlib]
  ubuntu: [libcdd-dev]
libcegui-mk2-dev:
  debian: [libcegui-mk2-dev]
  fedora: [cegui]
  gentoo: [dev-games/cegui]
  nixos: [cegui]
  ubuntu: [libcegui-mk2-dev]
libcereal-dev:
  arch: [cereal]
  debian: [libcereal-dev]
  fedora: [cereal-devel]
  gentoo: [dev-libs/cereal]
  openembedded: [libcereal@meta-oe]
  ubuntu: [libcereal-dev]
libceres:
  debian:
    bookworm: [libceres3]
    bullseye: [libceres1]
    trixie: [libceres4t64]
  fedora: [ceres-solver]
  opensuse:
    leap: [libceres3]
    tumbleweed: [libceres4]
  rhel: [ceres-solver]
  ubuntu:
    focal: null
    jammy: [libceres2]
    noble: [libceres4t64]
libceres-dev:
  arch: [ceres-solver]
  debian: [libceres-dev]
  fedora: [ceres-solver-devel, suitesparse-devel, flexiblas-devel]
  gentoo: ['sci-libs/ceres-solver[sparse,lapack]']
  nixos: [ceres-solver]
  openembedded: [ceres-solver@meta-oe]
  rhel:
    '*': [ceres-solver-devel, suitesparse-devel, flexiblas-devel]
    '8': [ceres-solver-devel]
  ubuntu: [libceres-dev]
libcgroup-dev:
  debian: [libcgroup-dev]
  fedora: [libcgroup-devel]
  gentoo: [dev-libs/libcgroup]
  nixos: [libcgroup]
  openembedded: [libcgroup@openembedded-core]
  ubuntu: [libcgroup-dev]
libclang-dev:
  arch: [clang]
  debian: [libclang-dev]
  fedora: [clang-devel]
  gentoo: [sys-devel/clang]
  nixos: [clang]
  openembedded: [clang@openembedded-core]
  rhel: [clang-devel]
  ubuntu: [libclang-dev]
libcoin60-dev:
  arch: [coin]
  debian:
    wheezy: [libcoin60-dev]
  fedora: [Coin2-devel]
  gentoo: [=media-libs/coin-3.1.3*]
  ubuntu: [libcoin60-dev]
libcoin80-dev:
  arch: [coin]
  debian:
    '*': [libcoin-dev]
    stretch: [libcoin80-dev]
  fedora: [Coin2-devel]
  ubuntu:
    '*': [libcoin-dev]
    bionic: [libcoin80-dev]
libconfig++-dev:
  arch: [libconfig]
  debian: [libconfig++-dev]
  fedora: [libconfig-devel]
  gentoo: ['dev-libs/libconfig[cxx]']
  nixos: [libconfig]
  rhel: [libconfig-devel]
  ubuntu: [libconfig++-dev]
libconfig-dev:
  arch: [libconfig]
  debian: [libconfig-dev]
  fedora: [libconfig-devel]
  gentoo: ['dev-libs/libconfig[cxx]']
  nixos: [libconfig]
  openembedded: [libconfig@openembedded-core]
  rhel: [libconfig-devel]
  ubuntu: [libconfig-dev]
libconsole-bridge-dev:
  alpine: [console_bridge-dev]
  debian: [libconsole-bridge-dev]
  fedora: [console-bridge-devel]
  freebsd: [ros-console_bridge]
  gentoo: [dev-libs/console_bridge]
  nixos: [console-bridge]
  openembedded: [console-bridge@meta-ros-common]
  opensuse: [libconsole_bridge0]
  rhel: [console-bridge-devel]
  slackware: [console_bridge]
  ubuntu: [libconsole-bridge-dev]
libcos4-dev:
  debian: [libcos4-dev]
  ubuntu: [libcos4-dev]
libcpp-httplib-dev:
  debian:
    '*': [libcpp-httplib-dev]
    bullseye: null
  fedora: [cpp-httplib-devel]
  gentoo: [cpp-httplib]
  nixos: [httplib]
  osx:
    homebrew:
      packages: [cpp-httplib]
  rhel: [cpp-httplib-devel]
  ubuntu:
    '*': [libcpp-httplib-dev]
    bionic: null
    focal: null
libcpprest-dev:
  debian:
    buster: [libcpprest-dev]
    stretch: [libcpprest-dev]
  fedora: [cpprest-devel]
  openembedded: [cpprest@meta-oe]
  ubuntu: [libcpprest-dev]
libcunit-dev:
  alpine: [cunit-dev]
  arch: [cunit]
  debian: [libcunit1-dev]
  fedora: [CUnit-devel]
  gentoo: [dev-util/cunit]
  nixos: [cunit]
  openembedded: [cunit@meta-oe]
  rhel: [CUnit-devel]
  ubuntu: [libcunit1-dev]
libcurl:
  alpine: [libcurl]
  arch: [curl]
  debian:
    '*': [libcurl4t64]
    bookworm: [libcurl4]
  fedora: [libcurl]
  gentoo: [net-misc/curl]
  nixos: [curl]
  opensuse: [curl]
  rhel: [libcurl]
  ubuntu:
    '*': [libcurl4t64]
    focal: [libcurl4]
    jammy: [libcurl4]
libcurl-dev:
  alpine: [curl-dev]
  arch: [curl]
  debian: [libcurl4-openssl-dev]
  fedora: [libcurl-devel]
  gentoo: [net-misc/curl]
  nixos: [curl]
  opensuse: [libcurl-devel]
  rhel: [libcurl-devel]
  ubuntu: [libcurl4-openssl-dev]
libcxxopts-dev:
  alpine: [cxxopts-dev]
  arch: [cxxopts]
  debian: [libcxxopts-dev]
  fedora: [cxxopts-devel]
  gentoo: [dev-libs/cxxopts]
  nixos: [cxxopts]
  openembedded: [cxxopts@meta-oe]
  opensuse:
    '*': [cxxopts]
    '15.2': null
  osx: [cxxopts]
  rhel: [cxxopts-devel]
  ubuntu:
    '*': [libcxxopts-dev]
    focal: null
libdbus-dev:
  arch: [dbus]
  debian: [libdbus-1-dev]
  fedora: [dbus-devel]
  gentoo: [sys-apps/dbus]
  nixos: [dbus]
  openembedded: [dbus@openembedded-core]
  rhel: [dbus-devel]
  ubuntu: [libdbus-1-dev]
libdc1394-dev:
  arch:
    pacman:
      packages: [libdc1394]
  debian:
    '*': [libdc1394-dev]
    buster: [libdc1394-22-dev]
    stretch: [libdc1394-22-dev]
  fedora: [libdc1394-devel]
  gentoo: [media-libs/libdc1394]
  nixos: [libdc1394]
  openembedded: [libdc1394@meta-multimedia]
  osx:
    macports:
      packages: [libdc1394]
  ubuntu:
    '*': [libdc1394-dev]
    bionic: [libdc1394-22-dev]
    focal: [libdc1394-22-dev]
libdevil-dev:
  arch: [devil]
  debian: [libdevil-dev]
  fedora: [DevIL-devel]
  gentoo: [media-libs/devil]
  nixos: [libdevil]
  ubuntu: [libdevil-dev]
libdlib-dev:
  debian: [libdlib-dev]
  fedora: [dlib-devel]
  gentoo:
    portage:
      packages: [sci-libs/dlib]
  nixos: [dlib]
  ubuntu:
    '*': [libdlib-dev]
libdmtx-dev:
  arch: [libdmtx]
  debian: [libdmtx-dev]
  fedora: [libdmtx-devel]
  gentoo: [media-libs/libdmtx]
  nixos: [libdmtx]
  ubuntu: [libdmtx-dev]
libdpkg-dev:
  arch: [dpkg]
  debian: [libdpkg-dev]
  fedora: [dpkg-devel]
  nixos: [dpkg]
  openembedded: [dpkg@openembedded-core]
  rhel: [dpkg-devel]
  ubuntu: [libdpkg-dev]
libdraco-dev:
  arch: [draco]
  debian: [libdraco-dev]
  fedora: [draco-devel, draco-static]
  nixos: [draco]
  rhel:
    '*': [draco-devel, draco-static]
    '8': null
  ubuntu:
    '*': [libdraco-dev]
    focal: null
libdrm-dev:
  arch: [libdrm]
  debian: [libdrm-dev]
  fedora: [libdrm-devel]
  gentoo: [x11-libs/libdrm]
  nixos: [libdrm]
  ubuntu: [libdrm-dev]
libdw-dev:
  arch: [libelf]
  debian: [libdw-dev]
  fedora: [elfutils-devel]
  gentoo: [dev-libs/elfutils]
  nixos: [elfutils]
  openembedded: [elfutils@openembedded-core]
  opensuse: [libdw-devel]
  osx:
    homebrew:
      packages: [elfutils]
  rhel: [elfutils-devel]
  ubuntu: [libdw-dev]
libdwarf-dev:
  alpine: [libdwarf-dev]
  arch: [libdwarf]
  debian: [libdwarf-dev]
  fedora: [libdwarf-devel]
  gentoo: [dev-libs/libdwarf]
  nixos: [libdwarf]
  openembedded: [libdwarf]
  opensuse: [libdwarf-devel]
  osx:
    homebrew:
      packages: [dwarfutils]
  rhel: [libdwarf-devel]
  ubuntu: [libdwarf-dev]
libdxflib-dev:
  debian: [libdxflib-dev]
  fedora: [libdxflib-devel]
  nixos: [libsForQt5.dxflib]
  ubuntu: [libdxflib-dev]
libedit:
  arch: [libedit]
  debian: [libedit2]
  fedora: [libedit]
  gentoo: [dev-libs/libedit]
  macports: [libedit]
  nixos: [libedit]
  openembedded: [libedit@openembedded-core]
  rhel: [libedit]
  ubuntu: [libedit2]
libedit-dev:
  arch: [libedit]
  debian: [libedit-dev]
  fedora: [libedit-devel]
  gentoo: [dev-libs/libedit]
  macports: [libedit]
  nixos: [libedit]
  openembedded: [libedit@openembedded-core]
  rhel: [libedit-devel]
  ubuntu: [libedit-dev]
libepoxy-dev:
  alpine: [libepoxy-dev]
  arch: [libepoxy]
  debian: [libepoxy-dev]
  fedora: [libepoxy-devel]
  nixos: [libepoxy]
  openembedded: [libepoxy@openembedded-core]
  opensuse: [libepoxy-devel]
  rhel: [libepoxy-devel]
  ubuntu: [libepoxy-dev]
libesd0-dev:
  debian: [libesd0-dev]
  fedora: [esound-devel]
  ubuntu: [libesd0-dev]
libespeak-dev:
  debian: [libespeak-dev]
  fedora: [espeak-devel]
  gentoo: [app-accessibility/espeak]
  nixos: [espeak]
  openembedded: [espeak@meta-oe]
  ubuntu: [libespeak-dev]
libespeak-ng1:
  arch: [espeak-ng]
  debian: [libespeak-ng1]
  fedora: [espeak-ng]
  opensuse: [libespeak-ng1]
  rhel:
    '*': [espeak-ng]
    '7': null
  ubuntu: [libespeak-ng1]
libestools-dev:
  debian:
    buster: [libestools-dev]
    stretch: [libestools-dev]
    wheezy: [libestools2.1-dev]
  fedora: [speech-tools-libs-devel]
  gentoo: [app-accessibility/festival]
  ubuntu:
    '*': [libestools-dev]
libev-dev:
  arch: [libev]
  debian: [libev-dev]
  fedora: [libev-devel]
  gentoo: [dev-libs/libev]
  nixos: [libev]
  openembedded: [libev@meta-oe]
  ubuntu: [libev-dev]
libevdev-dev:
  arch: [libevdev]
  debian: [libevdev-dev]
  fedora: [libevdev-devel]
  gentoo: [dev-libs/libevdev]
  nixos: [libevdev]
  openembedded: [libevdev@openembedded-core]
  ubuntu: [libevdev-dev]
libevent-dev:
  alpine: [libevent-dev]
  arch: [libevent]
  debian: [libevent-dev]
  fedora: [libevent-devel]
  nixos: [libevent]
  openembedded: [libevent@openembedded-core]
  opensuse: [libevent-devel]
  rhel: [libevent-devel]
  ubuntu: [libevent-dev]
libexif:
  alpine: [libexif]
  arch: [libexif]
  debian: [libexif12]
  fedora: [libexif]
  gentoo: [media-libs/libexif]
  nixos: [libexif]
  openembedded: [libexif@openembedded-core]
  opensuse: [libexif]
  osx:
    homebrew:
      packages: [libexif]
  rhel: [libexif]
  ubuntu: [libexif12]
libexif-dev:
  alpine: [libexif-dev]
  arch: [libexif]
  debian: [libexif-dev]
  fedora: [libexif-devel]
  gentoo: [media-libs/libexif]
  nixos: [libexif]
  openembedded: [libexif@openembedded-core]
  opensuse: [libexif]
  osx:
    homebrew:
      packages: [libexif]
  rhel: [libexif-devel]
  ubuntu: [libexif-dev]
libexiv2-dev:
  alpine: [exiv2-dev]
  arch: [exiv2]
  debian: [libexiv2-dev]
  fedora: [exiv2-devel]
  gentoo: [media-gfx/exiv2]
  nixos: [exiv2]
  opensuse: [libexiv2-devel]
  osx:
    homebrew:
      packages: [exiv2]
  rhel: [exiv2-devel]
  ubuntu: [libexiv2-dev]
libexpat1-dev:
  arch: [expat]
  debian: [libexpat1-dev]
  fedora: [expat-devel]
  gentoo: [dev-libs/expat]
  openembedded: [expat@openembedded-core]
  ubuntu: [libexpat1-dev]
libexpected-dev:
  alpine: [tl-expected]
  arch: [tl-expected]
  debian: [libexpected-dev]
  fedora: [expected-devel]
  gentoo: [dev-cpp/expected]
  nixos: [tl-expected-nixpkgs]
  osx:
    homebrew:
      packages: [tl-expected]
  rhel: [expected-devel]
  ubuntu: [libexpected-dev]
libext2fs-dev:
  alpine: [e2fsprogs-dev]
  arch: [e2fsprogs]
  debian: [libext2fs-dev]
  fedora: [e2fsprogs-devel]
  nixos: [e2fsprogs]
  opensuse: [libext2fs-devel]
  rhel: [e2fsprogs-devel]
  ubuntu: [libext2fs-dev]
libfccp-dev:
  debian: [libfccp-dev]
  ubuntu: [libfccp-dev]
libfcl:
  debian:
    '*': [libfcl0.7]
    bullseye: [libfcl0.6]
    buster: [libfcl0.5]
  fedora: [fcl]
  gentoo: [sci-libs/fcl]
  nixos: [fcl]
  openembedded: [fcl@meta-ros-common]
  rhel: [fcl]
  ubuntu:
    '*': [libfcl0.7]
    focal: [libfcl0.5]
libfcl-dev:
  debian: [libfcl-dev]
  fedora: [fcl-devel]
  gentoo: [sci-libs/fcl]
  nixos: [fcl]
  openembedded: [fcl@meta-ros-common]
  rhel:
    '*': [fcl-devel]
    '7': null
  ubuntu:
    '*': [libfcl-dev]
libffi-dev:
  arch: [libffi]
  debian: [libffi-dev]
  fedora: [libffi-devel]
  gentoo: [virtual/libffi]
  nixos: [libffi]
  openembedded: [libffi@openembedded-core]
  ubuntu: [libffi-dev]
libfftw3:
  arch: [fftw]
  debian: [libfftw3-3, libfftw3-dev]
  fedora: [fftw, fftw-devel]
  gentoo: ['sci-libs/fftw:3.0']
  nixos: [fftw, fftwSinglePrec]
  openembedded: [fftw@meta-oe]
  ubuntu: [libfftw3-3, libfftw3-dev]
libfl-dev:
  debian: [libfl-dev]
  fedora: [libfl-devel]
  nixos: [flex]
  opensuse: [libfl-devel]
  ubuntu: [libfl-dev]
libflac-dev:
  alpine: [flac-dev]
  debian: [libflac-dev]
  fedora: [flac-devel]
  opensuse: [flac-devel]
  rhel: [flac-devel]
  ubuntu: [libflac-dev]
libflann:
  arch: [flann]
  debian:
    '*': [libflann1.9]
    wheezy: [libflann1.7]
  fedora: [flann]
  gentoo: [sci-libs/flann]
  macports: [flann]
  nixos: [flann]
  openembedded: [libflann@meta-ros-common]
  rhel: [flann]
  ubuntu:
    '*': [libflann1.9]
libflann-dev:
  arch: [flann]
  debian: [libflann-dev]
  fedora: [flann-devel]
  gentoo: [sci-libs/flann]
  macports: [flann]
  nixos: [flann]
  openembedded: [libflann@meta-ros-common]
  rhel: [flann-devel]
  ubuntu: [libflann-dev]
libflatbuffers-dev:
  alpine: [flatbuffers-dev]
  arch: [flatbuffers]
  debian: [libflatbuffers-dev]
  fedora: [flatbuffers-devel]
  freebsd: [flatbuffers]
  gentoo: [dev-libs/flatbuffers]
  nixos: [flatbuffers]
  opensuse:
    '*': [flatbuffers-devel]
    '15.2': null
    '15.3': null
  osx:
    homebrew:
      packages: [flatbuffers]
    macports:
      packages: [flatbuffers]
  rhel:
    '*': [flatbuffers-devel]
    '8': null
  ubuntu: [libflatbuffers-dev]
libfltk-dev:
  arch: [fltk]
  debian:
    buster: [libfltk1.3-dev]
    stretch: [libfltk1.3-dev]
    wheezy: [libfltk1.1-dev]
  fedora: [fltk-devel]
  freebsd: [fltk]
  gentoo: [x11-libs/fltk]
  macports: [fltk]
  nixos: [fltk]
  openembedded: [fltk@meta-oe]
  opensuse: [fltk-devel]
  rhel: [fltk-devel]
  slackware: [fltk]
  ubuntu: [libfltk1.3-dev]
libfontconfig1-dev:
  arch: [fontconfig]
  debian: [libfontconfig1-dev]
  fedora: [fontconfig-devel]
  gentoo: [media-libs/fontconfig]
  ubuntu: [libfontconfig1-dev]
libfreeimage:
  alpine: [freeimage]
  arch: [freeimage]
  debian: [libfreeimage3]
  fedora: [freeimage]
  opensuse: [libfreeimage3]
  rhel: [freeimage]
  ubuntu: [libfreeimage3]
libfreeimage-dev:
  alpine: [freeimage-dev]
  arch: [freeimage]
  debian: [libfreeimage-dev]
  fedora: [freeimage-devel]
  nixos: [freeimage]
  opensuse: [freeimage-devel]
  rhel: [freeimage-devel]
  ubuntu: [libfreeimage-dev]
libfreenect-dev:
  debian: [libfreenect-dev]
  fedora: [libfreenect-devel]
  nixos: [freenect]
  openembedded: [libfreenect@meta-ros-common]
  rhel:
    '*': [libfreenect-devel]
    '7': null
  ubuntu: [libfreenect-dev]
libfreetype-dev:
  alpine: [freetype-dev]
  arch: [freetype2]
  debian:
    '*': [libfreetype-dev]
    buster: [libfreetype6-dev]
  fedora: [freetype-devel]
  freebsd: [freetype2]
  gentoo: [media-libs/freetype]
  nixos: [freetype]
  openembedded: [freetype@openembedded-core]
  opensuse: [freetype-devel]
  rhel: [freetype-devel]
  ubuntu:
    '*': [libfreetype-dev]
    bionic: [libfreetype6-dev]
libfreetype6:
  alpine: [freetype]
  arch: [freetype2]
  debian: [libfreetype6]
  fedora: [freetype]
  freebsd: [freetype2]
  gentoo: [media-libs/freetype]
  nixos: [freetype]
  openembedded: [freetype@openembedded-core]
  rhel: [freetype]
  ubuntu: [libfreetype6]
libfreetype6-dev:
  alpine: [freetype-dev]
  arch: [freetype2]
  debian: [libfreetype6-dev]
  fedora: [freetype-devel]
  gentoo: [media-libs/freetype]
  nixos: [freetype]
  openembedded: [freetype@openembedded-core]
  rhel: [freetype-devel]
  ubuntu: [libfreetype6-dev]
libftdi-dev:
  arch: [libftdi]
  debian: [libftdi-dev]
  fedora: [libftdi-devel]
  gentoo: [dev-embedded/libftdi]
  nixos: [libftdi]
  openembedded: [libftdi@meta-oe]
  opensuse: [libftdi1-devel]
  rhel: [libftdi-devel]
  ubuntu: [libftdi-dev]
libftdi1-dev:
  arch: [libftdi]
  debian: [libftdi1-dev]
  fedora: [libftdi-devel]
  gentoo: [dev-embedded/libftdi]
  nixos: [libftdi1]
  ubuntu: [libftdi1-dev]
libftdipp-dev:
  debian:
    buster: [libftdipp1-dev]
    stretch: [libftdipp1-dev]
    wheezy: [libftdipp-dev]
  fedora: [libftdi-c++-devel]
  gentoo: ['dev-embedded/libftdi[cxx]']
  openembedded: [libftdi@meta-oe]
  ubuntu:
    bionic: [libftdipp1-dev]
libftgl-dev:
  arch: [ftgl]
  debian: [libftgl-dev]
  fedora: [ftgl-devel]
  gentoo: [media-libs/ftgl]
  nixos: [ftgl]
  openembedded: [ftgl@meta-oe]
  ubuntu: [libftgl-dev]
libfyaml-dev:
  alpine: [libfyaml-dev]
  debian:
    '*': [libfyaml-dev]
    bullseye: null
  fedora: [libfyaml-devel]
  nixos: [libfyaml]
  openembedded: [libfyaml@meta-ros2]
  opensuse:
    '*': [libfyaml]
    '15.2': null
  ubuntu:
    '*': [libfyaml-dev]
    focal: null
libg2o-dev:
  debian:
    '*': [libg2o-dev]
    bookworm: null
    bullseye: null
  nixos: [g2o]
  osx:
    homebrew:
      packages: [g2o]
  ubuntu:
    '*': [libg2o-dev]
    focal: null
    jammy: null
libgazebo-dev:
  debian:
    bullseye: [libgazebo-dev]
    buster: [libgazebo11-dev]
  fedora: [gazebo-devel]
  gentoo: [=sci-electronics/gazebo-11*]
  ubuntu:
    focal: [libgazebo11-dev]
    jammy: [libgazebo-dev]
libgazebo11-dev:
  debian:
    buster: [libgazebo11-dev]
  gentoo: [=sci-electronics/gazebo-11*]
  nixos: [gazebo_11]
  ubuntu:
    focal: [libgazebo11-dev]
    jammy: [libgazebo-dev]
libgazebo5-dev:
  arch: [gazebo]
  gentoo: [=sci-electronics/gazebo-5*]
  ubuntu: [libgazebo5-dev]
libgazebo7-dev:
  arch: [gazebo]
  debian:
    buster: [libgazebo7-dev]
    stretch: [libgazebo7-dev]
  gentoo: [=sci-electronics/gazebo-7*]
  nixos: [gazebo_7]
  opensuse: [gazebo-devel]
  slackware: [gazebo]
  ubuntu: [libgazebo7-dev]
libgazebo9-dev:
  debian:
    buster: [libgazebo9-dev]
    stretch: [libgazebo9-dev]
  gentoo: [sci-electronics/gazebo]
  nixos: [gazebo_9]
  ubuntu:
    bionic: [libgazebo9-dev]
libgconf2:
  debian: [libgconf-2-4]
  fedora: [GConf2]
  gentoo: ['gnome-base/gconf:2']
  nixos: [gnome2.GConf]
  ubuntu: [libgconf-2-4]
libgdal-dev:
  arch: [gdal]
  debian: [libgdal-dev]
  fedora: [gdal-devel]
  nixos: [gdal]
  openembedded: [gdal@meta-ros-common]
  opensuse: [gdal-devel]
  rhel: [gdal-devel]
  ubuntu: [libgdal-dev]
libgeographiclib-dev:
  debian:
    wheezy: [libgeographiclib-dev]
  fedora: [GeographicLib-devel]
  gentoo: [sci-geosciences/geographiclib]
  nixos: [geographiclib]
  ubuntu: [libgeographiclib-dev]
libgeos++-dev:
  arch: [geos]
  debian: [libgeos++-dev]
  fedora: [geos-devel]
  gentoo: [sci-libs/geos]
  nixos: [geos]
  openembedded: [geos@meta-oe]
  rhel: [geos-devel]
  ubuntu: [libgeos++-dev]
libgeotiff-dev:
  arch: [libgeotiff]
  debian: [libgeotiff-dev]
  fedora: [libgeotiff]
  gentoo: [sci-libs/libgeotiff]
  nixos: [libgeotiff]
  ubuntu: [libgeotiff-dev]
libgflags-dev:
  arch: [gflags]
  debian: [libgflags-dev]
  fedora: [gflags-devel]
  gentoo: [dev-cpp/gflags]
  nixos: [gflags]
  openembedded: [gflags@meta-oe]
  opensuse: [gflags-devel]
  rhel: [gflags-devel]
  ubuntu: [libgflags-dev]
libgfortran3:
  arch: [gcc-libs]
  debian: [libgfortran3]
  fedora: [libgfortran]
  gentoo: ['sys-devel/gcc[fortran]']
  ubuntu: [libgfortran3]
libgif-dev:
  arch: [giflib]
  debian: [libgif-dev]
  fedora: [giflib-devel]
  gentoo: [media-libs/giflib]
  nixos: [giflib]
  ubuntu: [libgif-dev]
libgirepository-dev:
  arch: [gobject-introspection]
  debian: [libgirepository1.0-dev]
  fedora: [gobject-introspection-devel]
  gentoo: [dev-libs/gobject-introspection]
  nixos: [gobject-introspection]
  ubuntu: [libgirepository1.0-dev]
libgit2-dev:
  alpine: [libgit2-dev]
  debian: [libgit2-dev]
  fedora: [libgit2-devel]
  opensuse: [libgit2-devel]
  rhel: [libgit2-devel]
  ubuntu: [libgit2-dev]
libglew-dev:
  arch: [glew]
  debian: [libglew-dev]
  fedora: [glew-devel]
  gentoo: [media-libs/glew]
  nixos: [glew]
  openembedded: [glew@openembedded-core]
  opensuse: [glew-devel]
  rhel: [glew-devel]
  ubuntu: [libglew-dev]
libglfw3-dev:
  arch: [glfw]
  debian: [libglfw3-dev]
  fedora: [glfw-devel]
  gentoo: [media-libs/glfw]
  nixos: [glfw3]
  openembedded: [glfw@meta-intel-realsense]
  rhel: [glfw-devel]
  ubuntu:
    '*': [libglfw3-dev]
libglib-dev:
  arch: [glib2]
  debian: [libglib2.0-dev, libglib2.0-dev-bin]
  fedora: [glib2-devel]
  gentoo: [dev-libs/glib]
  nixos: [glib]
  openembedded: [glib-2.0@openembedded-core]
  rhel: [glib2-devel]
  ubuntu: [libglib2.0-dev, libglib2.0-dev-bin]
libglm-dev:
  arch: [glm]
  debian: [libglm-dev]
  fedora: [glm-devel]
  gentoo: [media-libs/glm]
  nixos: [glm]
  rhel: [glm-devel]
  ubuntu: [libglm-dev]
libglui-dev:
  debian: [libglui-dev]
  fedora: [glui-devel]
  ubuntu: [libglui-dev]
libglw1-mesa:
  debian:
    '*': [libglw1t64-mesa]
    bookworm: [libglw1-mesa]
  fedora: [mesa-libGLw]
  gentoo: [x11-libs/libGLw]
  ubuntu:
    '*': [libglw1t64-mesa]
    focal: [libglw1-mesa]
    jammy: [libglw1-mesa]
libgmock-dev:
  alpine: [gmock]
  arch: [gtest]
  debian: [libgmock-dev]
  fedora: [gmock-devel]
  freebsd: [googlemock]
  gentoo: [dev-cpp/gtest]
  nixos: [gtest]
  openembedded: [gtest@meta-oe]
  opensuse: [gmock]
  osx:
    homebrew: [googletest]
  rhel: [gmock-devel]
  ubuntu: [libgmock-dev]
libgmp:
  arch: [gmp]
  debian: [libgmp-dev]
  fedora: [gmp-devel]
  gentoo: [dev-libs/gmp]
  nixos: [gmp]
  osx:
    homebrew:
      packages: [gpgme]
  ubuntu: [libgmp-dev]
libgnutls28-dev:
  alpine: [gnutls-dev]
  arch: [gnutls]
  debian: [libgnutls28-dev]
  fedora: [gnutls-devel]
  opensuse: [libgnutls-devel]
  rhel: [gnutls-devel]
  ubuntu: [libgnutls28-dev]
libgomp1:
  arch: [gcc-libs]
  debian: [libgomp1]
  gentoo: [sys-libs/gcc]
  ubuntu: [libgomp1]
libgoogle-glog-dev:
  arch: [google-glog]
  debian: [libgoogle-glog-dev]
  fedora: [glog-devel]
  gentoo: [dev-cpp/glog]
  nixos: [glog]
  openembedded: [glog@meta-oe]
  opensuse: [glog-devel]
  rhel: [glog-devel]
  ubuntu: [libgoogle-glog-dev]
libgpgme-dev:
  alpine: [gpgme-dev]
  arch: [gpgme]
  debian: [libgpgme-dev]
  fedora: [gpgme-devel]
  freebsd: [gpgme]
  gentoo: [app-crypt/gpgme]
  nixos: [gpgme]
  openembedded: [gpgme@openembedded-core]
  opensuse: [libgpgme-devel]
  rhel: [gpgme-devel]
  ubuntu:
    '*': [libgpgme-dev]
libgphoto-dev:
  arch: [libgphoto2]
  debian: [libgphoto2-dev]
  fedora: [libgphoto2-devel]
  gentoo: [media-gfx/gphoto2]
  nixos: [libgphoto2]
  openembedded: [libgphoto2@meta-oe]
  rhel: [libgphoto2-devel]
  ubuntu:
    '*': [libgphoto2-dev]
libgpiod-dev:
  arch: [libgpiod]
  debian: [libgpiod-dev]
  fedora: [libgpiod-devel]
  gentoo: [dev-libs/libgpiod]
  nixos: [libgpiod_1]
  openembedded: [libgpiod@meta-oe]
  opensuse: [libgpiod-devel]
  rhel:
    '*': [libgpiod-devel]
    '7': null
  ubuntu: [libgpiod-dev]
libgps:
  arch: [gpsd]
  debian: [libgps-dev]
  fedora: [gpsd-devel]
  gentoo: [sci-geosciences/gpsd]
  nixos: [gpsd]
  openembedded: [gpsd@meta-oe]
  opensuse: [gpsd-devel]
  rhel: [gpsd-devel]
  ubuntu: [libgps-dev]
libgrpc:
  alpine: [grpc-dev]
  arch: [grpc]
  debian: [libgrpc++-dev]
  fedora: [grpc-devel]
  gentoo: [net-libs/grpc]
  nixos: [grpc]
  openembedded: [grpc@meta-oe]
  opensuse: [grpc-devel]
  osx:
    homebrew:
      packages: [grpc]
    macports:
      packages: [grpc]
  rhel:
    '*': [grpc-devel]
    '8': null
  ubuntu: [libgrpc++-dev]
libgsl:
  arch: [gsl]
  debian: [libgsl-dev]
  fedora: [gsl-devel]
  gentoo: [sci-libs/gsl]
  macports: [gsl]
  nixos: [gsl]
  openembedded: [gsl@meta-oe]
  rhel: [gsl-devel]
  ubuntu: [libgsl-dev]
libgstreamer-plugins-bad1.0-dev:
  arch: [gst-plugins-bad]
  debian: [libgstreamer-plugins-bad1.0-dev]
  fedora: [gstreamer1-plugins-bad-free-devel]
  gentoo: ['media-libs/gst-plugins-bad:1.0']
  nixos: [gst_all_1.gst-plugins-bad]
  ubuntu: [libgstreamer-plugins-bad1.0-dev]
libgstreamer-plugins-base0.10-0:
  debian:
    wheezy: [libgstreamer-plugins-base0.10-0]
  gentoo: ['media-libs/gst-plugins-base:0.10']
  ubuntu: [libgstreamer-plugins-base0.10-0]
libgstreamer-plugins-base0.10-dev:
  debian:
    wheezy: [libgstreamer-plugins-base0.10-dev]
  gentoo: ['media-libs/gst-plugins-base:0.10']
  ubuntu: [libgstreamer-plugins-base0.10-dev]
libgstreamer-plugins-base1.0-dev:
  arch: [gst-plugins-base]
  debian: [libgstreamer-plugins-base1.0-dev]
  fedora: [gstreamer1-plugins-base-devel]
  gentoo: ['media-libs/gst-plugins-base:1.0']
  nixos: [gst_all_1.gst-plugins-base]
  openembedded: [gstreamer1.0-plugins-base@openembedded-core]
  opensuse: [gstreamer-plugins-base-devel]
  rhel: [gstreamer1-plugins-base-devel]
  ubuntu: [libgstreamer-plugins-base1.0-dev]
libgstreamer0.10-0:
  debian:
    wheezy: [libgstreamer0.10-0]
  gentoo: ['media-libs/gstreamer:0.10']
  ubuntu: [libgstreamer0.10-0]
libgstreamer0.10-dev:
  debian:
    wheezy: [libgstreamer0.10-dev]
  gentoo: ['media-libs/gstreamer:0.10']
  ubuntu: [libgstreamer0.10-dev]
libgstreamer1.0-dev:
  arch: [gstreamer]
  debian: [libgstreamer1.0-dev]
  fedora: [gstreamer1-devel]
  gentoo: ['media-libs/gstreamer:1.0']
  nixos: [gst_all_1.gstreamer]
  openembedded: [gstreamer1.0@openembedded-core]
  opensuse: [gstreamer-devel]
  rhel: [gstreamer1-devel]
  ubuntu: [libgstreamer1.0-dev]
libgstrtspserver-1.0-0:
  arch: [gst-rtsp-server]
  debian: [libgstrtspserver-1.0-0]
  fedora: [gstreamer1-rtsp-server]
  nixos: [gst_all_1.gst-rtsp-server]
  ubuntu: [libgstrtspserver-1.0-0]
libgstrtspserver-1.0-dev:
  arch: [gst-rtsp-server]
  debian: [libgstrtspserver-1.0-dev]
  fedora: [gstreamer1-rtsp-server-devel]
  nixos: [gst_all_1.gst-rtsp-server]
  ubuntu: [libgstrtspserver-1.0-dev]
libgtest-dev:
  alpine: [gtest-dev]
  arch: [gtest]
  debian: [libgtest-dev]
  fedora: [gtest-devel]
  gentoo: [dev-cpp/gtest]
  nixos: [gtest]
  opensuse: [gtest]
  osx:
    homebrew: [googletest]
  rhel: [gtest-devel]
  ubuntu: [libgtest-dev]
libgtkmm:
  arch: [gtkmm]
  debian: [libgtkmm-2.4-dev]
  fedora: [gtkmm24]
  gentoo: [dev-cpp/gtkmm]
  openembedded: [gtkmm@meta-oe]
  ubuntu: [libgtkmm-2.4-dev]
libgtkmm3.0-dev:
  alpine: [gtkmm3-dev]
  arch: [gtkmm3]
  debian: [libgtkmm-3.0-dev]
  fedora: [gtkmm30-devel]
  gentoo: ['dev-cpp/gtkmm:3.0']
  rhel: [gtkmm30-devel]
  ubuntu: [libgtkmm-3.0-dev]
libgts:
  arch: [gts]
  debian: [libgts-dev]
  fedora: [gts]
  gentoo: [sci-libs/gts]
  nixos: [gts]
  openembedded: [gts@meta-ros-common]
  ubuntu: [libgts-dev]
libhal-dev:
  arch:
    pacman:
      packages: [hal]
  debian: [libhal-dev]
  ubuntu: [libhal-dev]
libhdf5-dev:
  arch: [hdf5]
  debian: [libhdf5-dev]
  fedora: [hdf5-devel]
  gentoo: [sci-libs/hdf5]
  nixos: [hdf5]
  openembedded: [hdf5@meta-oe]
  rhel: [hdf5-devel]
  ubuntu: [libhdf5-dev]
libhidapi-dev:
  arch: [hidapi]
  debian: [libhidapi-dev]
  fedora: [hidapi-devel]
  gentoo: [dev-libs/hidapi]
  nixos: [hidapi]
  openembedded: [hidapi@meta-oe]
  ubuntu: [libhidapi-dev]
libhpptools-dev:
  debian: [libhpptools-dev]
  ubuntu: [libhpptools-dev]
libi2c-dev:
  arch: [linux-api-headers]
  debian: [libi2c-dev]
  fedora: [libi2c-devel]
  gentoo: [sys-apps/i2c-tools]
  nixos: [i2c-tools]
  ubuntu: [libi2c-dev]
libicu-dev:
  arch: [icu]
  debian: [libicu-dev]
  fedora: [libicu-devel]
  gentoo: [dev-libs/icu]
  nixos: [icu]
  rhel: [libicu-devel]
  ubuntu: [libicu-dev]
libignition-common3:
  debian:
    buster: [libignition-common3]
  nixos: [ignition.common3]
  ubuntu:
    focal: [libignition-common3]
libignition-common4:
  debian:
    buster: [libignition-common4]
  ubuntu:
    focal: [libignition-common4]
libignition-fuel-tools4:
  debian:
    buster: [libignition-fuel-tools4]
  nixos: [ignition.fuel-tools4]
  ubuntu:
    focal: [libignition-fuel-tools4]
libignition-fuel-tools6:
  debian:
    buster: [libignition-fuel-tools6]
  ubuntu:
    focal: [libignition-fuel-tools6]
libignition-gazebo3:
  debian:
    buster: [libignition-gazebo3]
  ubuntu:
    focal: [libignition-gazebo3]
libignition-gazebo5:
  debian:
    buster: [libignition-gazebo5]
  ubuntu:
    focal: [libignition-gazebo5]
libignition-gui3:
  debian:
    buster: [libignition-gui3]
  ubuntu:
    focal: [libignition-gui3]
libignition-gui5:
  debian:
    buster: [libignition-gui5]
  ubuntu:
    focal: [libignition-gui5]
libignition-launch2:
  debian:
    buster: [libignition-launch2]
  ubuntu:
    focal: [libignition-launch2]
libignition-launch4:
  debian:
    buster: [libignition-launch4]
  ubuntu:
    focal: [libignition-launch4]
libignition-math6:
  debian:
    buster: [libignition-math6]
  gentoo: ['sci-libs/ignition-math:6']
  nixos: [ignition.math6]
  ubuntu:
    focal: [libignition-math6]
libignition-msgs5:
  debian:
    buster: [libignition-msgs5]
  nixos: [ignition.msgs5]
  ubuntu:
    focal: [libignition-msgs5]
libignition-msgs7:
  debian:
    buster: [libignition-msgs7]
  ubuntu:
    focal: [libignition-msgs7]
libignition-physics2:
  debian:
    buster: [libignition-physics2]
  ubuntu:
    focal: [libignition-physics2]
libignition-physics4:
  debian:
    buster: [libignition-physics4]
  ubuntu:
    focal: [libignition-physics4]
libignition-rendering3:
  debian:
    buster: [libignition-rendering3]
  ubuntu:
    focal: [libignition-rendering3]
libignition-rendering5:
  debian:
    buster: [libignition-rendering5]
  ubuntu:
    focal: [libignition-rendering5]
libignition-sensors3:
  debian:
    buster: [libignition-sensors3]
  ubuntu:
    focal: [libignition-sensors3]
libignition-sensors5:
  debian:
    buster: [libignition-sensors5]
  ubuntu:
    focal: [libignition-sensors5]
libignition-transport10:
  debian:
    buster: [libignition-transport10]
  ubuntu:
    focal: [libignition-transport10]
libignition-transport8:
  debian:
    buster: [libignition-transport8]
  nixos: [ignition.transport8]
  ubuntu:
    focal: [libignition-transport8]
libignition-utils1:
  debian:
    buster: [libignition-utils1]
  ubuntu:
    focal: [libignition-utils1]
libiio-dev:
  arch: [libiio]
  debian: [libiio-dev]
  fedora: [libiio-devel]
  gentoo: [net-libs/libiio]
  nixos: [libiio]
  ubuntu: [libiio-dev]
libimage-exiftool-perl:
  arch: [perl-image-exiftool]
  debian: [libimage-exiftool-perl]
  gentoo: [media-libs/exiftool]
  nixos: [perlPackages.ImageExifTool]
  ubuntu: [libimage-exiftool-perl]
libirrlicht-dev:
  arch: [irrlicht]
  debian: [libirrlicht-dev]
  fedora: [irrlicht-devel]
  gentoo: [dev-games/irrlicht]
  nixos: [irrlicht]
  ubuntu: [libirrlicht-dev]
libiw-dev:
  arch: [wireless_tools]
  debian: [libiw-dev]
  fedora: [wireless-tools-devel]
  gentoo: [net-wireless/wireless-tools]
  nixos: [wirelesstools]
  openembedded: [iw@openembedded-core]
  ubuntu: [libiw-dev]
libjack-dev:
  arch: [jack2]
  debian: [libjack-dev]
  fedora: [jack-audio-connection-kit-devel]
  openembedded: [jack@meta-oe]
  rhel: [jack-audio-connection-kit-devel]
  ubuntu: [libjack-dev]
libjackson-json-java:
  debian: [libjackson-json-java]
  gentoo: [dev-java/jackson]
  ubuntu: [libjackson-json-java]
libjansson-dev:
  arch: [jansson]
  debian: [libjansson-dev]
  fedora: [jansson-devel]
  gentoo: [dev-libs/jansson]
  nixos: [jansson]
  rhel: [jansson-devel]
  ubuntu: [libjansson-dev]
libjaxp1.3-java:
  debian: [libjaxp1.3-java]
libjchart2d-java:
  debian: [libjchart2d-java]
  ubuntu: [libjchart2d-java]
libjpeg:
  arch: [libjpeg-turbo]
  debian: [libjpeg-dev]
  fedora: [libjpeg-turbo-devel]
  freebsd: [libjpeg-turbo]
  gentoo: [virtual/jpeg]
  macports: [jpeg]
  nixos: [libjpeg]
  openembedded: [jpeg@openembedded-core]
  opensuse: [libjpeg8-devel]
  rhel: [libjpeg-turbo-devel]
  slackware: [libjpeg-turbo]
  ubuntu: [libjpeg-dev]
libjson-c-dev:
  alpine: [json-c-dev]
  arch: [json-c]
  debian: [libjson-c-dev]
  fedora: [json-c-devel]
  gentoo: ['dev-libs/json-c:0']
  nixos: [json_c]
  openembedded: [jsoncpp@meta-oe]
  opensuse: [libjson-c-devel]
  rhel: [json-c-devel]
  ubuntu: [libjson-c-dev]
libjson-glib:
  arch: [json-glib]
  debian: [libjson-glib-dev]
  fedora: [json-glib]
  gentoo: [dev-libs/json-glib]
  nixos: [json-glib]
  openembedded: [json-glib@openembedded-core]
  ubuntu: [libjson-glib-dev]
libjson-java:
  debian: [libjson-java]
  gentoo: [dev-java/json]
  ubuntu: [libjson-java]
libjson0-dev:
  arch: [json-c]
  debian: [libjson0-dev]
  fedora: [json-c-devel]
  gentoo: ['dev-libs/json-c:0']
  openembedded: [jsoncpp@meta-oe]
  rhel: [json-c-devel]
  ubuntu: [libjson0-dev]
libjsoncpp:
  arch: [jsoncpp]
  debian: [libjsoncpp1]
  fedora: [jsoncpp]
  gentoo: [dev-libs/jsoncpp]
  nixos: [jsoncpp]
  openembedded: [jsoncpp@meta-oe]
  opensuse: [libjsoncpp19]
  rhel: [jsoncpp]
  ubuntu:
    '*': [libjsoncpp26]
    bionic: [libjsoncpp1]
    focal: [libjsoncpp1]
    jammy: [libjsoncpp25]
    noble: [libjsoncpp25]
libjsoncpp-dev:
  arch: [jsoncpp]
  debian: [libjsoncpp-dev]
  fedora: [jsoncpp-devel]
  gentoo: [dev-libs/jsoncpp]
  nixos: [jsoncpp]
  openembedded: [jsoncpp@meta-oe]
  opensuse: [jsoncpp-devel]
  rhel: [jsoncpp-devel]
  ubuntu: [libjsoncpp-dev]
libjsonrpccpp-client0:
  debian:
    '*': [libjsonrpccpp-client0t64]
    bookworm: [libjsonrpccpp-client0]
  ubuntu:
    '*': [libjsonrpccpp-client0t64]
    focal: [libjsonrpccpp-client0]
    jammy: [libjsonrpccpp-client0]
libjsonrpccpp-common0:
  debian:
    '*': [libjsonrpccpp-common0t64]
    bookworm: [libjsonrpccpp-common0]
  ubuntu:
    '*': [libjsonrpccpp-common0t64]
    focal: [libjsonrpccpp-common0]
    jammy: [libjsonrpccpp-common0]
libjsonrpccpp-dev:
  debian: [libjsonrpccpp-dev]
  ubuntu: [libjsonrpccpp-dev]
libjsonrpccpp-server0:
  debian:
    '*': [libjsonrpccpp-server0t64]
    bookworm: [libjsonrpccpp-server0]
  ubuntu:
    '*': [libjsonrpccpp-server0t64]
    focal: [libjsonrpccpp-server0]
    jammy: [libjsonrpccpp-server0]
libjsonrpccpp-tools:
  debian: [libjsonrpccpp-tools]
  ubuntu: [libjsonrpccpp-tools]
libkdtree++-dev:
  debian: [libkdtree++-dev]
  fedora: [libkdtree++-devel]
  ubuntu: [libkdtree++-dev]
libkml-dev:
  debian: [libkml-dev]
  fedora: [libkml-devel]
  nixos: [libkml]
  rhel:
    '*': [libkml-devel]
    '7': null
  ubuntu: [libkml-dev]
liblapack-dev:
  arch: [lapack]
  debian: [liblapack-dev]
  fedora: [lapack-devel]
  gentoo: [virtual/lapack]
  nixos: [liblapack]
  openembedded: [lapack@meta-oe]
  opensuse: [lapack-devel]
  rhel: [lapack-devel]
  ubuntu: [liblapack-dev]
liblapacke-dev:
  arch: [lapacke]
  debian: [liblapacke-dev]
  fedora: [lapack-devel]
  ubuntu: [liblapacke-dev]
liblcm:
  debian: [liblcm1]
  nixos: [lcm]
  ubuntu:
    '*': [liblcm1]
liblcm-dev:
  debian: [liblcm-dev]
  nixos: [lcm.dev]
  ubuntu:
    '*': [liblcm-dev]
libleptonica-dev:
  arch: [leptonica]
  debian: [libleptonica-dev]
  fedora: [leptonica-devel]
  gentoo: [media-libs/leptonica]
  nixos: [leptonica]
  openembedded: [leptonica@meta-oe]
  ubuntu: [libleptonica-dev]
liblinear-dev:
  debian: [liblinear-dev]
  fedora: [liblinear-devel]
  gentoo: [dev-libs/liblinear]
  nixos: [liblinear]
  ubuntu: [liblinear-dev]
liblinphone-dev:
  debian: [liblinphone-dev]
  fedora: [linphone-devel]
  gentoo: [net-voip/linphone]
  nixos: [liblinphone]
  ubuntu: [liblinphone-dev]
liblmdb-dev:
  alpine: [lmdb-dev]
  arch: [lmdb]
  debian: [liblmdb-dev]
  fedora: [lmdb-devel]
  gentoo: [dev-db/lmdb]
  macports: [lmdb]
  nixos: [lmdb]
  opensuse: [lmdb-devel]
  rhel: [lmdb-devel]
  ubuntu: [liblmdb-dev]
liblodepng-dev:
  debian: [liblodepng-dev]
  ubuntu:
    '*': [liblodepng-dev]
    focal: null
    jammy: null
liblttng-ctl-dev:
  debian: [liblttng-ctl-dev]
  fedora: [lttng-tools-devel]
  nixos: [lttng-tools]
  openembedded: [lttng-tools@openembedded-core]
  opensuse: [lttng-tools-devel]
  rhel: [lttng-tools-devel]
  ubuntu: [liblttng-ctl-dev]
liblttng-ust:
  alpine: [lttng-ust]
  arch: [lttng-ust]
  debian:
    '*': [liblttng-ust1t64]
    bookworm: [liblttng-ust1]
    bullseye: [liblttng-ust0]
  fedora: [lttng-ust]
  freebsd: [lttng-ust]
  gentoo: [dev-util/lttng-ust]
  nixos: [lttng-ust]
  openembedded: [lttng-ust@openembedded-core]
  opensuse: [lttng-ust-devel]
  rhel: [lttng-ust]
  ubuntu:
    '*': [liblttng-ust1t64]
    focal: null
    jammy: [liblttng-ust1]
liblttng-ust-dev:
  arch: [lttng-ust]
  debian: [liblttng-ust-dev]
  fedora: [lttng-ust-devel]
  freebsd: [lttng-ust]
  gentoo: [dev-util/lttng-ust]
  nixos: [lttng-ust]
  openembedded: [lttng-ust@openembedded-core]
  rhel: [lttng-ust-devel]
  ubuntu: [liblttng-ust-dev]
liblz4:
  arch: [lz4]
  debian: [liblz4-1]
  fedora: [lz4-libs]
  freebsd: [liblz4]
  nixos: [lz4]
  openembedded: [lz4@openembedded-core]
  opensuse:
    '*': [liblz4]
    '15.2': null
  rhel: [lz4-libs]
  ubuntu: [liblz4-1]
liblz4-dev:
  arch: [lz4]
  debian: [liblz4-dev]
  fedora: [lz4-devel]
  freebsd: [liblz4]
  nixos: [lz4]
  openembedded: [lz4@openembedded-core]
  opensuse:
    '*': [liblz4-devel]
    '15.2': null
  rhel: [lz4-devel]
  ubuntu: [liblz4-dev]
liblzma-dev:
  arch: [xz]
  debian: [liblzma-dev]
  fedora: [xz-devel]
  nixos: [xz]
  ubuntu: [liblzma-dev]
libmagick:
  arch: [imagemagick]
  debian: [libmagick++-dev]
  fedora: [ImageMagick-c++-devel]
  gentoo: [virtual/imagemagick-tools]
  nixos: [imagemagick]
  ubuntu: [libmagick++-dev]
libmarble-dev:
  arch: [marble]
  debian: [libmarble-dev]
  fedora: [marble-widget-qt5-devel]
  gentoo: [kde-base/marble]
  ubuntu: [libmarble-dev]
libmbedtls-dev:
  arch: [mbedtls]
  debian: [libmbedtls-dev]
  ubuntu: [libmbedtls-dev]
libmicrohttpd:
  arch: [libmicrohttpd]
  debian: [libmicrohttpd-dev]
  fedora: [libmicrohttpd-devel]
  gentoo: [net-libs/libmicrohttpd]
  nixos: [libmicrohttpd]
  openembedded: [libmicrohttpd@openembedded-core]
  rhel: [libmicrohttpd-devel]
  ubuntu: [libmicrohttpd-dev]
libmlpack-dev:
  debian: [libmlpack-dev]
  fedora: [mlpack-devel]
  ubuntu: [libmlpack-dev]
libmm-glib-dev:
  debian: [libmm-glib-dev]
  fedora: [ModemManager-glib-devel]
  rhel: [ModemManager-glib-devel]
  ubuntu: [libmm-glib-dev]
libmm-glib0:
  debian: [libmm-glib0]
  fedora: [ModemManager-glib]
  opensuse: [libmm-glib0]
  rhel: [ModemManager-glib]
  ubuntu: [libmm-glib0]
libmnl-dev:
  alpine: [libmnl-dev]
  arch: [libmnl]
  debian: [libmnl-dev]
  fedora: [libmnl-devel]
  openembedded: [libmnl@openembedded-core]
  opensuse: [libmnl-devel]
  rhel: [libmnl-devel]
  ubuntu: [libmnl-dev]
libmockito-java:
  debian: [libmockito-java]
  fedora: [mockito]
  gentoo: [dev-java/mockito]
  rhel: [mockito]
  ubuntu: [libmockito-java]
libmodbus-dev:
  debian: [libmodbus-dev]
  fedora: [libmodbus-devel]
  nixos: [libmodbus]
  openembedded: [libmodbus@meta-oe]
  rhel: [libmodbus-devel]
  ubuntu: [libmodbus-dev]
libmodbus5:
  debian: [libmodbus5]
  fedora: [libmodbus]
  gentoo: [dev-libs/libmodbus]
  nixos: [libmodbus]
  ubuntu: [libmodbus5]
libmongoc-1.0-0:
  arch: [mongo-c-driver]
  debian:
    '*': [libmongoc-1.0-0t64]
    bookworm: [libmongoc-1.0-0]
  gentoo: [dev-libs/mongo-c-driver]
  nixos: [mongoc]
  ubuntu:
    '*': [libmongoc-1.0-0t64]
    focal: [libmongoc-1.0-0]
    jammy: [libmongoc-1.0-0]
libmongoc-dev:
  arch: [mongo-c-driver]
  debian: [libmongoc-dev]
  nixos: [mongoc]
  ubuntu: [libmongoc-dev]
libmongoclient-dev:
  debian: [libmongoclient-dev]
  fedora: [mongo-cxx-driver]
  openembedded: [mongodb@meta-oe]
  rhel:
    '7': [mongo-cxx-driver-devel]
  ubuntu: [libmongoclient-dev]
libmotif-dev:
  arch: [lesstif]
  debian: [libmotif-dev]
  fedora: [motif-devel]
  gentoo: [x11-libs/motif]
  ubuntu: [libmotif-dev]
libmp3lame-dev:
  arch: [lame]
  debian: [libmp3lame-dev]
  fedora: [lame-devel]
  gentoo: [media-sound/lame]
  rhel: [lame-devel]
  ubuntu: [libmp3lame-dev]
libmpg123-dev:
  arch: [mpg123]
  debian: [libmpg123-dev]
  fedora: [mpg123-devel]
  nixos: [mpg123]
  openembedded: [mpg123@openembedded-core]
  ubuntu: [libmpg123-dev]
libmpich-dev:
  debian: [libmpich-dev]
  fedora: [mpich-devel]
  gentoo: [sys-cluster/mpich]
  nixos: [mpich]
  openembedded: [mpich@meta-oe]
  ubuntu: [libmpich-dev]
libmpich2-dev:
  debian: [libmpich2-dev]
  gentoo: [sys-cluster/mpich2]
  nixos: [mpich]
  ubuntu: [libmpich2-dev]
libmsgsl-dev:
  alpine: [msgsl]
  arch: [microsoft-gsl]
  debian: [libmsgsl-dev]
  fedora: [guidelines-support-library-devel]
  gentoo: [dev-cpp/ms-gsl]
  ubuntu: [libmsgsl-dev]
libmysql++-dev:
  arch: [mysql++]
  debian: [libmysql++-dev]
  fedora: [mysql++-devel]
  ubuntu: [libmysql++-dev]
libmysql++3v5:
  arch: [mysql++]
  debian:
    '*': [libmysql++3t64]
    bookworm: [libmysql++3v5]
  fedora: [mysql++]
  ubuntu:
    '*': [libmysql++3t64]
    focal: [libmysql++3v5]
    jammy: [libmysql++3v5]
libmysqlclient-dev:
  arch: [mariadb]
  debian: [libmysqlclient-dev]
  fedora: [mariadb-devel]
  gentoo: [virtual/libmysqlclient]
  macports: [mysql5]
  opensuse: [libmysqlclient-devel]
  ubuntu: [libmysqlclient-dev]
libmysqlcppconn-dev:
  debian: [libmysqlcppconn-dev]
  gentoo: [dev-db/mysql-connector-c++]
  opensuse: [libmysqlcppconn-devel]
  ubuntu: [libmysqlcppconn-dev]
libnanoflann-dev:
  debian:
    '*': [libnanoflann-dev]
    buster: null
  gentoo: [sci-libs/nanoflann]
  nixos: [nanoflann]
  ubuntu:
    '*': [libnanoflann-dev]
    bionic: null
    focal: null
libnanopb-dev:
  debian: [libnanopb-dev]
  nixos: [nanopb]
  openembedded: [nanopb@meta-oe]
  ubuntu:
    '*': [libnanopb-dev]
    bionic: null
libnanovdb-dev:
  debian: [libnanovdb-dev]
  fedora:
    '*': [openvdb-nanovdb-devel]
    '41': null
    '42': null
  ubuntu:
    '*': [libnanovdb-dev]
    'focal': null
    'jammy': null
libncurses:
  arch: [ncurses]
  debian: [libncurses6]
  fedora: [ncurses]
  gentoo: [sys-libs/ncurses]
  nixos: [ncurses]
  osx:
    homebrew:
      packages: [ncurses]
  rhel: [ncurses]
  ubuntu: [libncurses6]
libncurses-dev:
  arch: [ncurses]
  debian: [libncurses-dev]
  fedora: [ncurses-devel]
  freebsd: [ncurses]
  gentoo: [sys-libs/ncurses]
  macports: [ncurses]
  nixos: [ncurses]
  openembedded: [ncurses@openembedded-core]
  rhel: [ncurses-devel]
  ubuntu: [libncurses-dev]
libneon27-gnutls-dev:
  debian: [libneon27-gnutls-dev]
  gentoo: [net-libs/neon]
  ubuntu: [libneon27-gnutls-dev]
libnewmat10-dev:
  debian: [libnewmat10-dev]
  ubuntu: [libnewmat10-dev]
libnl-3:
  arch: [libnl]
  debian: [libnl-3-200, libnl-genl-3-200, libnl-route-3-200]
  fedora: [libnl3]
  gentoo: ['dev-libs/libnl:3']
  nixos: [libnl]
  openembedded: [libnl@openembedded-core]
  ubuntu: [libnl-3-200, libnl-genl-3-200, libnl-route-3-200]
libnl-3-dev:
  arch: [libnl]
  debian: [libnl-3-dev, libnl-genl-3-dev, libnl-route-3-dev]
  fedora: [libnl3-devel]
  gentoo: ['dev-libs/libnl:3']
  nixos: [libnl]
  openembedded: [libnl@openembedded-core]
  ubuntu: [libnl-3-dev, libnl-genl-3-dev, libnl-route-3-dev]
libnl-dev:
  debian: [libnl-dev]
  gentoo: [dev-libs/libnl]
  openembedded: [libnl@openembedded-core]
  ubuntu: [libnl-dev]
libnlopt-cxx-dev:
  arch: [nlopt]
  debian:
    '*': [libnlopt-cxx-dev]
    stretch: null
  fedora: [NLopt-devel]
  gentoo: [sci-libs/nlopt]
  nixos: [nlopt]
  ubuntu:
    '*': [libnlopt-cxx-dev]
    bionic: null
libnlopt-dev:
  arch: [nlopt]
  debian: [libnlopt-dev]
  fedora: [NLopt-devel]
  gentoo: [sci-libs/nlopt]
  nixos: [nlopt]
  ubuntu: [libnlopt-dev]
libnlopt0:
  arch: [nlopt]
  debian: [libnlopt0]
  fedora: [NLopt]
  gentoo: [sci-libs/nlopt]
  nixos: [nlopt]
  ubuntu: [libnlopt0]
libnotify:
  arch: [libnotify]
  debian: [libnotify-dev]
  fedora: [libnotify-devel]
  gentoo: [x11-libs/libnotify]
  nixos: [libnotify]
  openembedded: [libnotify@openembedded-core]
  ubuntu: [libnotify-dev]
libnss3-dev:
  arch: [nss]
  debian: [libnss3-dev]
  fedora: [nss-devel]
  gentoo: [=dev-libs/nss-3*]
  nixos: [nss]
  ubuntu: [libnss3-dev]
liboctomap-dev:
  debian: [liboctomap-dev]
  fedora: [octomap-devel]
  nixos: [octomap]
  rhel: [octomap-devel]
  ubuntu: [liboctomap-dev]
libogg:
  arch: [libogg]
  debian: [libogg-dev]
  fedora: [libogg-devel]
  freebsd: [libogg]
  gentoo: [media-libs/libogg]
  macports: [libogg]
  nixos: [libogg]
  openembedded: [libogg@openembedded-core]
  opensuse: [libogg-devel]
  rhel: [libogg-devel]
  slackware: [libogg]
  ubuntu: [libogg-dev]
libogre:
  arch: [ogre]
  debian:
    bookworm: [libogre-1.12-dev]
    buster: [libogre-1.9.0v5]
    stretch: [libogre-1.9.0v5]
    wheezy: [libogre-dev]
  fedora: [ogre-devel]
  freebsd: [ogre3d]
  gentoo: [dev-games/ogre]
  macports: [ogre]
  nixos: [ogre1_9]
  openembedded: [ogre@meta-ros-common]
  opensuse: [ogre-devel]
  slackware: [ogre]
  ubuntu:
    '*': [libogre-1.9.0t64]
    focal: [libogre-1.9.0v5]
    jammy: [libogre-1.9.0v5]
libogre-1.12-dev:
  debian:
    bullseye: [libogre-1.12-dev]
  ubuntu:
    focal: [libogre-1.12-dev]
    jammy: [libogre-1.12-dev]
libogre-dev:
  arch: [ogre]
  debian:
    bullseye: [libogre-1.9-dev]
    buster: [libogre-1.9-dev]
    stretch: [libogre-1.9-dev]
    wheezy: [libogre-dev]
  fedora: [ogre-devel]
  freebsd: [ogre3d]
  gentoo: [dev-games/ogre]
  macports: [ogre]
  nixos: [ogre1_9]
  openembedded: [ogre@meta-ros-common]
  opensuse: [libOgreMain-devel, libOgreOverlay-devel, libOgrePaging-devel, libOgreProperty-devel, libOgreRTShaderSystem-devel, libOgreTerrain-devel, libOgreVolume-devel]
  slackware: [ogre]
  ubuntu: [libogre-1.9-dev]
libogre1.12.10:
  debian:
    bullseye: [libogre1.12.10]
  ubuntu:
    jammy: [libogre1.12.10]
libois-dev:
  arch: [ois]
  debian: [libois-dev]
  fedora: [ois-devel]
  gentoo: [dev-games/ois]
  nixos: [ois]
  ubuntu: [libois-dev]
libomp-dev:
  arch: [openmp]
  debian: [libomp-dev]
  fedora: [libomp-devel]
  gentoo: [sys-libs/libomp]
  nixos: [llvmPackages.openmp]
  openembedded: [openmp@openembedded-core]
  rhel:
    '*': [libomp-devel]
    '7': null
  ubuntu: [libomp-dev]
libopal-dev:
  debian: [libopal-dev]
  fedora: [opal-devel]
  gentoo: [net-libs/opal]
  ubuntu: [libopal-dev]
libopen3d-dev:
  debian:
    '*': [libopen3d-dev]
    buster: null
  ubuntu:
    '*': [libopen3d-dev]
    bionic: null
    focal: null
    noble: null
libopenal-dev:
  arch: [openal]
  debian: [libopenal-dev]
  fedora: [openal-soft-devel]
  gentoo: [media-libs/openal]
  nixos: [openal]
  rhel: [openal-soft-devel]
  ubuntu: [libopenal-dev]
libopenblas-dev:
  arch: [openblas]
  debian: [libopenblas-dev]
  fedora: [openblas-devel]
  gentoo: [sci-libs/openblas]
  nixos: [openblas]
  openembedded: [openblas@meta-ros-common]
  rhel: [openblas-devel]
  ubuntu: [libopenblas-dev]
libopencv-contrib-dev:
  arch: [opencv]
  debian: [libopencv-contrib-dev]
  fedora: [opencv-contrib]
  gentoo: [media-libs/opencv]
  ubuntu: [libopencv-contrib-dev]
libopencv-core:
  debian:
    bookworm: [libopencv-core406]
    bullseye: [libopencv-core45]
    trixie: [libopencv-core410]
  fedora: [opencv-core]
  nixos: [opencv]
  rhel: [opencv-core]
  ubuntu:
    jammy: [libopencv-core4.5d]
    noble: [libopencv-core406t64]
    resolute: [libopencv-core410]
libopencv-core-dev:
  debian: [libopencv-core-dev]
  fedora: [opencv-devel]
  nixos: [opencv]
  rhel: [opencv-devel]
  ubuntu: [libopencv-core-dev]
libopencv-dev:
  alpine: [opencv-dev]
  arch: [opencv]
  debian: [libopencv-dev]
  fedora: [opencv-devel]
  freebsd: [opencv]
  gentoo: [media-libs/opencv]
  macports: [opencv]
  nixos: [opencv, opencv.cxxdev]
  openembedded: [opencv@meta-oe]
  opensuse: [opencv-devel]
  rhel: [opencv-devel]
  ubuntu: [libopencv-dev]
libopencv-highgui:
  debian:
    '*': [libopencv-highgui410]
    bookworm: [libopencv-highgui406]
    bullseye: [libopencv-highgui4.5]
  fedora: [opencv-highgui]
  nixos: [opencv]
  rhel:
    '*': [opencv-highgui]
    '8': [opencv-core]
    '9': [opencv-core]
  ubuntu:
    '*': [libopencv-highgui410]
    focal: null
    jammy: [libopencv-highgui4.5d]
    noble: [libopencv-highgui406t64]
libopencv-imgcodecs:
  debian:
    bookworm: [libopencv-imgcodecs406]
    bullseye: [libopencv-imgcodecs45]
    trixie: [libopencv-imgcodecs410]
  fedora: [opencv-imgcodecs]
  nixos: [opencv]
  rhel:
    '*': [opencv-imgcodecs]
    '8': [opencv-core]
    '9': [opencv-core]
  ubuntu:
    jammy: [libopencv-imgcodecs4.5d]
    noble: [libopencv-imgcodecs406t64]
    resolute: [libopencv-imgcodecs410]
libopencv-imgcodecs-dev:
  debian: [libopencv-imgcodecs-dev]
  fedora: [opencv-devel]
  nixos: [opencv]
  rhel: [opencv-devel]
  ubuntu: [libopencv-imgcodecs-dev]
libopencv-imgproc:
  debian:
    bookworm: [libopencv-imgproc406]
    bullseye: [libopencv-imgproc45]
    trixie: [libopencv-imgproc410]
  fedora: [opencv-imgproc]
  nixos: [opencv]
  rhel:
    '*': [opencv-imgproc]
    '8': [opencv-core]
    '9': [opencv-core]
  ubuntu:
    jammy: [libopencv-imgproc4.5d]
    noble: [libopencv-imgproc406t64]
    resolute: [libopencv-imgproc410]
libopencv-imgproc-dev:
  arch: [opencv]
  debian: [libopencv-imgproc-dev]
  fedora: [opencv-devel]
  gentoo: [media-libs/opencv]
  nixos: [opencv, opencv.cxxdev]
  openembedded: [opencv@meta-oe]
  rhel: [opencv-devel]
  ubuntu: [libopencv-imgproc-dev]
libopencv-videoio:
  debian:
    '*': [libopencv-videoio410]
    bookworm: [libopencv-videoio406]
    bullseye: [libopencv-videoio4.5]
  fedora: [opencv-videoio]
  nixos: [opencv]
  rhel:
    '*': [opencv-videoio]
    '8': [opencv-core]
    '9': [opencv-core]
  ubuntu:
    '*': [libopencv-videoio410]
    focal: null
    jammy: [libopencv-videoio4.5d]
    noble: [libopencv-videoio406t64]
libopenexr-dev:
  arch: [openexr]
  debian: [libopenexr-dev]
  fedora: [OpenEXR-devel]
  gentoo: [media-libs/openexr]
  nixos: [openexr]
  openembedded: [openexr@meta-ros-common]
  rhel: [OpenEXR-devel]
  ubuntu: [libopenexr-dev]
libopenni-dev:
  debian: [libopenni-dev]
  fedora: [openni-devel]
  gentoo: [dev-libs/OpenNI]
  openembedded: [openni@meta-ros2]
  rhel: [openni-devel]
  ubuntu: [libopenni-dev]
libopenni-nite-dev:
  debian: [libopenni-nite-dev]
  fedora: [openni-nite-devel]
libopenni-sensor-primesense-dev:
  debian: [libopenni-sensor-primesense-dev]
  fedora: [openni-primesense]
  ubuntu: [libopenni-sensor-primesense-dev]
libopenni2-dev:
  debian: [libopenni2-dev]
  fedora: [openni-devel]
  gentoo: [dev-libs/OpenNI2]
  nixos: [openni2]
  openembedded: [openni2@meta-ros2]
  rhel:
    '*': [libfreenect-openni]
    '7': null
  ubuntu: [libopenni2-dev]
libopenscenegraph:
  arch: [openscenegraph]
  debian: [openscenegraph, libopenscenegraph-dev]
  fedora: [OpenSceneGraph, OpenSceneGraph-devel, OpenThreads, OpenThreads-devel]
  gentoo: [dev-games/openscenegraph]
  nixos: [openscenegraph]
  openembedded: [openscenegraph@meta-ros2]
  opensuse: [OpenSceneGraph, libOpenSceneGraph-devel, libOpenThreads-devel]
  rhel:
    '*': [OpenSceneGraph, OpenSceneGraph-devel, OpenThreads, OpenThreads-devel]
    '8': null
  ubuntu: [openscenegraph, libopenscenegraph-dev]
libopensplice67:
  gentoo: [=sci-libs/opensplice-6.7.*]
  ubuntu:
    bionic: [libopensplice67]
libopensplice69:
  gentoo: [=sci-libs/opensplice-6.9.*]
  nixos: [opensplice_6_9]
  ubuntu:
    bionic: [libopensplice69]
libopenvdb:
  arch: [openvdb]
  debian:
    bullseye: [libopenvdb7.1]
    buster: [libopenvdb5.2]
    stretch: [libopenvdb3.2]
  fedora: [openvdb]
  gentoo: [media-gfx/openvdb]
  nixos: [openvdb]
  rhel:
    '*': [openvdb]
    '7': null
  ubuntu:
    bionic: [libopenvdb5.0]
    focal: [libopenvdb6.2]
    jammy: [libopenvdb8.1]
    noble: [libopenvdb10.0t64]
libopenvdb-dev:
  arch: [openvdb]
  debian: [libopenvdb-dev, libilmbase-dev]
  fedora: [openvdb-devel]
  gentoo: [media-gfx/openvdb]
  nixos: [openvdb]
  rhel:
    '*': [openvdb-devel]
    '7': null
  ubuntu: [libopenvdb-dev, libilmbase-dev]
libopus-dev:
  alpine: [opus-dev]
  arch: [opus]
  debian: [libopus-dev]
  fedora: [opus-devel]
  gentoo: [media-sound/opus]
  macports: [opus]
  nixos: [libopus]
  openembedded: [libopus@meta-oe]
  opensuse: [libopus-devel]
  rhel: [opus-devel]
  ubuntu: [libopus-dev]
liborocos-bfl:
  debian:
    '*': [liborocos-bfl0.8]
    stretch: null
  fedora: [orocos-bfl]
  ubuntu:
    '*': [liborocos-bfl0.8]
    bionic: null
liborocos-bfl-dev:
  debian: [liborocos-bfl-dev]
  fedora: [orocos-bfl-devel]
  ubuntu: [liborocos-bfl-dev]
liborocos-kdl:
  debian:
    '*': [liborocos-kdl1.5]
    bullseye: [liborocos-kdl1.4]
  fedora: [orocos-kdl]
  gentoo: [sci-libs/orocos_kdl]
  nixos: [orocos-kdl]
  openembedded: [orocos-kdl@meta-ros1-noetic]
  rhel:
    '*': [orocos-kdl]
    '7': null
  ubuntu:
    '*': [liborocos-kdl1.5]
    bionic: [liborocos-kdl1.3]
    focal: [liborocos-kdl1.4]
liborocos-kdl-dev:
  debian: [liborocos-kdl-dev]
  fedora: [orocos-kdl-devel]
  gentoo: [sci-libs/orocos_kdl]
  nixos: [orocos-kdl]
  openembedded: [orocos-kdl@meta-ros1-noetic]
  rhel:
    '*': [orocos-kdl-devel]
    '7': null
  ubuntu: [liborocos-kdl-dev]
libosmesa6-dev:
  arch: [mesa]
  debian: [libosmesa6-dev]
  fedora: [mesa-libOSMesa-devel]
  gentoo: ['media-libs/mesa[osmesa]']
  ubuntu: [libosmesa6-dev]
libpaho-mqtt:
  alpine: [paho-mqtt-c]
  debian: [libpaho-mqtt1.3]
  fedora: [paho-c]
  nixos: [paho-mqtt-c]
  openembedded: [paho-mqtt-c@meta-oe]
  opensuse: [libpaho-mqtt1]
  rhel: [paho-c]
  ubuntu:
    '*': [libpaho-mqtt1.3]
    bionic: null
    focal: null
libpaho-mqtt-dev:
  alpine: [paho-mqtt-c-dev]
  debian: [libpaho-mqtt-dev]
  fedora: [paho-c-devel]
  nixos: [paho-mqtt-c]
  openembedded: [paho-mqtt-c@meta-oe]
  opensuse: [libpaho-mqtt-devel]
  rhel: [paho-c-devel]
  ubuntu:
    '*': [libpaho-mqtt-dev]
    bionic: null
    focal: null
libpaho-mqttpp:
  debian:
    '*': [libpaho-mqttpp3-1]
    bullseye: null
  fedora: [paho-cpp]
  nixos: [paho-mqtt-cpp]
  openembedded: [paho-mqtt-cpp@meta-oe]
  rhel: [paho-cpp]
  ubuntu:
    '*': [libpaho-mqttpp3-1]
    bionic: null
    focal: null
libpaho-mqttpp-dev:
  debian:
    '*': [libpaho-mqttpp-dev]
    bullseye: null
  fedora: [paho-cpp-devel]
  nixos: [paho-mqtt-cpp]
  openembedded: [paho-mqtt-cpp@meta-oe]
  rhel: [paho-cpp-devel]
  ubuntu:
    '*': [libpaho-mqttpp-dev]
    bionic: null
    focal: null
libpcap:
  arch: [libpcap]
  debian: [libpcap0.8-dev]
  fedora: [libpcap-devel]
  gentoo: [net-libs/libpcap]
  macports: [libpcap]
  nixos: [libpcap]
  openembedded: [libpcap@openembedded-core]
  rhel: [libpcap-devel]
  ubuntu: [libpcap0.8-dev]
libpcl-all:
  debian:
    bookworm: [libpcl-apps1.13, libpcl-common1.13, libpcl-features1.13, libpcl-filters1.13, libpcl-io1.13, libpcl-kdtree1.13, libpcl-keypoints1.13, libpcl-ml1.13, libpcl-octree1.13, libpcl-outofcore1.13, libpcl-people1.13, libpcl-recognition1.13, libpcl-registration1.13, libpcl-sample-consensus1.13, libpcl-search1.13, libpcl-segmentation1.13, libpcl-stereo1.13, libpcl-surface1.13, libpcl-tracking1.13, libpcl-visualization1.13]
    bullseye: [libpcl-apps1.11, libpcl-common1.11, libpcl-features1.11, libpcl-filters1.11, libpcl-io1.11, libpcl-kdtree1.11, libpcl-keypoints1.11, libpcl-ml1.11, libpcl-octree1.11, libpcl-outofcore1.11, libpcl-people1.11, libpcl-recognition1.11, libpcl-registration1.11, libpcl-sample-consensus1.11, libpcl-search1.11, libpcl-segmentation1.11, libpcl-stereo1.11, libpcl-surface1.11, libpcl-tracking1.11, libpcl-visualization1.11]
    buster: [libpcl-apps1.9, libpcl-common1.9, libpcl-features1.9, libpcl-filters1.9, libpcl-io1.9, libpcl-kdtree1.9, libpcl-keypoints1.9, libpcl-ml1.9, libpcl-octree1.9, libpcl-outofcore1.9, libpcl-people1.9, libpcl-recognition1.9, libpcl-registration1.9, libpcl-sample-consensus1.9, libpcl-search1.9, libpcl-segmentation1.9, libpcl-stereo1.9, libpcl-surface1.9, libpcl-tracking1.9, libpcl-visualization1.9]
  fedora: [pcl, pcl-tools]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  opensuse: [pcl]
  rhel: [pcl, pcl-tools]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-apps1.8, libpcl-common1.8, libpcl-features1.8, libpcl-filters1.8, libpcl-io1.8, libpcl-kdtree1.8, libpcl-keypoints1.8, libpcl-ml1.8, libpcl-octree1.8, libpcl-outofcore1.8, libpcl-people1.8, libpcl-recognition1.8, libpcl-registration1.8, libpcl-sample-consensus1.8, libpcl-search1.8, libpcl-segmentation1.8, libpcl-stereo1.8, libpcl-surface1.8, libpcl-tracking1.8, libpcl-visualization1.8]
    focal: [libpcl-apps1.10, libpcl-common1.10, libpcl-features1.10, libpcl-filters1.10, libpcl-io1.10, libpcl-kdtree1.10, libpcl-keypoints1.10, libpcl-ml1.10, libpcl-octree1.10, libpcl-outofcore1.10, libpcl-people1.10, libpcl-recognition1.10, libpcl-registration1.10, libpcl-sample-consensus1.10, libpcl-search1.10, libpcl-segmentation1.10, libpcl-stereo1.10, libpcl-surface1.10, libpcl-tracking1.10, libpcl-visualization1.10]
    jammy: [libpcl-apps1.12, libpcl-common1.12, libpcl-features1.12, libpcl-filters1.12, libpcl-io1.12, libpcl-kdtree1.12, libpcl-keypoints1.12, libpcl-ml1.12, libpcl-octree1.12, libpcl-outofcore1.12, libpcl-people1.12, libpcl-recognition1.12, libpcl-registration1.12, libpcl-sample-consensus1.12, libpcl-search1.12, libpcl-segmentation1.12, libpcl-stereo1.12, libpcl-surface1.12, libpcl-tracking1.12, libpcl-visualization1.12]
    noble: [libpcl-apps1.14, libpcl-common1.14, libpcl-features1.14, libpcl-filters1.14, libpcl-io1.14, libpcl-kdtree1.14, libpcl-keypoints1.14, libpcl-ml1.14, libpcl-octree1.14, libpcl-outofcore1.14, libpcl-people1.14, libpcl-recognition1.14, libpcl-registration1.14, libpcl-sample-consensus1.14, libpcl-search1.14, libpcl-segmentation1.14, libpcl-stereo1.14, libpcl-surface1.14, libpcl-tracking1.14, libpcl-visualization1.14]
    resolute: [libpcl-apps1.15, libpcl-common1.15, libpcl-features1.15, libpcl-filters1.15, libpcl-io1.15, libpcl-kdtree1.15, libpcl-keypoints1.15, libpcl-ml1.15, libpcl-octree1.15, libpcl-outofcore1.15, libpcl-people1.15, libpcl-recognition1.15, libpcl-registration1.15, libpcl-sample-consensus1.15, libpcl-search1.15, libpcl-segmentation1.15, libpcl-stereo1.15, libpcl-surface1.15, libpcl-tracking1.15, libpcl-visualization1.15]
libpcl-all-dev:
  debian: [libpcl-dev]
  fedora: [pcl-devel]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  opensuse: [pcl]
  rhel: [pcl-devel]
  slackware: [pcl]
  ubuntu: [libpcl-dev]
libpcl-apps:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-apps1.11]
    buster: [libpcl-apps1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-apps1.8]
    focal: [libpcl-apps1.10]
    jammy: [libpcl-apps1.12]
    noble: [libpcl-apps1.14]
    resolute: [libpcl-apps1.15]
libpcl-common:
  alpine: [pcl-libs]
  debian:
    bookworm: [libpcl-common1.13]
    bullseye: [libpcl-common1.11]
    buster: [libpcl-common1.9]
    trixie: [libpcl-common1.15]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-common1.8]
    focal: [libpcl-common1.10]
    jammy: [libpcl-common1.12]
    noble: [libpcl-common1.14]
    resolute: [libpcl-common1.15]
libpcl-features:
  alpine: [pcl-libs]
  debian:
    bookworm: [libpcl-features1.13]
    bullseye: [libpcl-features1.11]
    buster: [libpcl-features1.9]
    trixie: [libpcl-features1.15]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-features1.8]
    focal: [libpcl-features1.10]
    jammy: [libpcl-features1.12]
    noble: [libpcl-features1.14]
    resolute: [libpcl-features1.15]
libpcl-filters:
  alpine: [pcl-libs]
  debian:
    bookworm: [libpcl-filters1.13]
    bullseye: [libpcl-filters1.11]
    buster: [libpcl-filters1.9]
    trixie: [libpcl-filters1.15]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-filters1.8]
    focal: [libpcl-filters1.10]
    jammy: [libpcl-filters1.12]
    noble: [libpcl-filters1.14]
    resolute: [libpcl-filters1.15]
libpcl-io:
  alpine: [pcl-libs]
  debian:
    bookworm: [libpcl-io1.13]
    bullseye: [libpcl-io1.11]
    buster: [libpcl-io1.9]
    trixie: [libpcl-io1.15]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-io1.8]
    focal: [libpcl-io1.10]
    jammy: [libpcl-io1.12]
    noble: [libpcl-io1.14]
    resolute: [libpcl-io1.15]
libpcl-kdtree:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-kdtree1.11]
    buster: [libpcl-kdtree1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-kdtree1.8]
    focal: [libpcl-kdtree1.10]
    jammy: [libpcl-kdtree1.12]
    noble: [libpcl-kdtree1.14]
    resolute: [libpcl-kdtree1.15]
libpcl-keypoints:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-keypoints1.11]
    buster: [libpcl-keypoints1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-keypoints1.8]
    focal: [libpcl-keypoints1.10]
    jammy: [libpcl-keypoints1.12]
    noble: [libpcl-keypoints1.14]
    resolute: [libpcl-keypoints1.15]
libpcl-ml:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-ml1.11]
    buster: [libpcl-ml1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-ml1.8]
    focal: [libpcl-ml1.10]
    jammy: [libpcl-ml1.12]
    noble: [libpcl-ml1.14]
    resolute: [libpcl-ml1.15]
libpcl-octree:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-octree1.11]
    buster: [libpcl-octree1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-octree1.8]
    focal: [libpcl-octree1.10]
    jammy: [libpcl-octree1.12]
    noble: [libpcl-octree1.14]
    resolute: [libpcl-octree1.15]
libpcl-outofcore:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-outofcore1.11]
    buster: [libpcl-outofcore1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-outofcore1.8]
    focal: [libpcl-outofcore1.10]
    jammy: [libpcl-outofcore1.12]
    noble: [libpcl-outofcore1.14]
    resolute: [libpcl-outofcore1.15]
libpcl-people:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-people1.11]
    buster: [libpcl-people1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-people1.8]
    focal: [libpcl-people1.10]
    jammy: [libpcl-people1.12]
    noble: [libpcl-people1.14]
    resolute: [libpcl-people1.15]
libpcl-recognition:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-recognition1.11]
    buster: [libpcl-recognition1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-recognition1.8]
    focal: [libpcl-recognition1.10]
    jammy: [libpcl-recognition1.12]
    noble: [libpcl-recognition1.14]
    resolute: [libpcl-recognition1.15]
libpcl-registration:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-registration1.11]
    buster: [libpcl-registration1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-registration1.8]
    focal: [libpcl-registration1.10]
    jammy: [libpcl-registration1.12]
    noble: [libpcl-registration1.14]
    resolute: [libpcl-registration1.15]
libpcl-sample-consensus:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-sample-consensus1.11]
    buster: [libpcl-sample-consensus1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-sample-consensus1.8]
    focal: [libpcl-sample-consensus1.10]
    jammy: [libpcl-sample-consensus1.12]
    noble: [libpcl-sample-consensus1.14]
    resolute: [libpcl-sample-consensus1.15]
libpcl-search:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-search1.11]
    buster: [libpcl-search1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-search1.8]
    focal: [libpcl-search1.10]
    jammy: [libpcl-search1.12]
    noble: [libpcl-search1.14]
    resolute: [libpcl-search1.15]
libpcl-segmentation:
  alpine: [pcl-libs]
  debian:
    bookworm: [libpcl-segmentation1.13]
    bullseye: [libpcl-segmentation1.11]
    buster: [libpcl-segmentation1.9]
    trixie: [libpcl-segmentation1.15]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-segmentation1.8]
    focal: [libpcl-segmentation1.10]
    jammy: [libpcl-segmentation1.12]
    noble: [libpcl-segmentation1.14]
    resolute: [libpcl-segmentation1.15]
libpcl-stereo:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-stereo1.11]
    buster: [libpcl-stereo1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-stereo1.8]
    focal: [libpcl-stereo1.10]
    jammy: [libpcl-stereo1.12]
    noble: [libpcl-stereo1.14]
    resolute: [libpcl-stereo1.15]
libpcl-surface:
  alpine: [pcl-libs]
  debian:
    bookworm: [libpcl-surface1.13]
    bullseye: [libpcl-surface1.11]
    buster: [libpcl-surface1.9]
    trixie: [libpcl-surface1.15]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-surface1.8]
    focal: [libpcl-surface1.10]
    jammy: [libpcl-surface1.12]
    noble: [libpcl-surface1.14]
    resolute: [libpcl-surface1.15]
libpcl-tracking:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-tracking1.11]
    buster: [libpcl-tracking1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-tracking1.8]
    focal: [libpcl-tracking1.10]
    jammy: [libpcl-tracking1.12]
    noble: [libpcl-tracking1.14]
    resolute: [libpcl-tracking1.15]
libpcl-visualization:
  alpine: [pcl-libs]
  debian:
    bullseye: [libpcl-visualization1.11]
    buster: [libpcl-visualization1.9]
  fedora: [pcl]
  freebsd: [libpcl]
  gentoo: [sci-libs/pcl]
  macports: [libpcl]
  nixos: [pcl]
  openembedded: [pcl@meta-ros-common]
  rhel: [pcl]
  slackware: [pcl]
  ubuntu:
    bionic: [libpcl-visualization1.8]
    focal: [libpcl-visualization1.10]
    jammy: [libpcl-visualization1.12]
    noble: [libpcl-visualization1.14]
    resolute: [libpcl-visualization1.15]
libpcsclite-dev:
  alpine: [pcsc-lite-dev]
  arch: [pcsclite]
  debian: [libpcsclite-dev]
  fedora: [pcsc-lite-devel]
  gentoo: [sys-apps/pcsc-lite]
  nixos: [pcsclite]
  ubuntu: [libpcsclite-dev]
libpcsclite1:
  arch: [pcsclite]
  debian: [libpcsclite1]
  fedora: [pcsc-lite-libs]
  opensuse: [libpcsclite1]
  rhel: [pcsc-lite-libs]
  ubuntu: [libpcsclite1]
libphonon:
  debian: [libphonon4]
  fedora: [phonon]
  gentoo: [media-libs/phonon]
  ubuntu: [libphonon4]
libphonon-dev:
  debian: [libphonon-dev]
  fedora: [phonon-devel]
  gentoo: [media-libs/phonon]
  ubuntu: [libphonon-dev]
libpng++-dev:
  arch: [png++]
  debian: [libpng++-dev]
  gentoo: [dev-cpp/pngpp]
  nixos: [pngpp]
  ubuntu: [libpng++-dev]
libpng-dev:
  arch: [libpng]
  debian: [libpng-dev]
  fedora: [libpng-devel]
  freebsd: [png]
  gentoo: [media-libs/libpng]
  macports: [libpng]
  nixos: [libpng]
  openembedded: [libpng@openembedded-core]
  opensuse: [libpng16-devel, libpng16-compat-devel]
  rhel: [libpng-devel]
  slackware: [libpng]
  ubuntu:
    '*': [libpng-dev]
libpng12-dev:
  arch: [libpng12]
  debian: [libpng12-dev]
  fedora: [libpng12-devel]
  freebsd: [png]
  gentoo: ['media-libs/libpng:1.2']
  macports: [libpng]
  nixos: [libpng12]
  opensuse: [libpng12-devel]
  slackware: [libpng]
  ubuntu: [libpng12-dev]
libpoco-dev:
  alpine: [poco-dev]
  arch: [poco]
  debian: [libpoco-dev]
  fedora: [poco-devel]
  freebsd: [poco]
  gentoo: [dev-libs/poco]
  macports: [poco]
  nixos: [poco]
  openembedded: [poco@meta-oe]
  opensuse: [poco-devel]
  rhel:
    '*': [poco-devel]
    '8': null
  slackware: [poco]
  ubuntu: [libpoco-dev]
libpocofoundation9:
  debian: [libpocofoundation9]
  fedora: [poco-foundation]
  ubuntu: [libpocofoundation9]
libpopt-dev:
  arch: [popt]
  debian: [libpopt-dev]
  fedora: [popt-devel]
  gentoo: [dev-libs/popt]
  nixos: [popt]
  openembedded: [popt@openembedded-core]
  ubuntu: [libpopt-dev]
libpq-dev:
  arch: [postgresql-libs]
  debian: [libpq-dev]
  fedora: [libpq-devel]
  gentoo: [dev-db/postgresql]
  nixos: [postgresql]
  ubuntu: [libpq-dev]
libpqxx:
  arch: [libpqxx]
  debian:
    buster: [libpqxx-6.2]
    stretch: [libpqxx-4.0v5]
    wheezy: [libpqxx-3.1]
  fedora: [libpqxx]
  gentoo: [dev-libs/libpqxx]
  nixos: [libpqxx]
  ubuntu:
    bionic: [libpqxx-4.0v5]
    focal: [libpqxx-6.4]
    jammy: [libpqxx-6.4]
    noble: [libpqxx-7.8t64]
libpqxx-dev:
  arch: [libpqxx]
  debian: [libpqxx-dev]
  fedora: [libpqxx-devel]
  gentoo: [dev-libs/libpqxx]
  nixos: [libpqxx]
  ubuntu: [libpqxx-dev]
libprocps-dev:
  arch: [libprocps]
  debian: [libprocps-dev]
  fedora: [procps-ng-devel]
  nixos: [procps]
  openembedded: [procps@openembedded-core]
  ubuntu: [libprocps-dev]
libprocps6:
  debian:
    stretch: [libprocps6]
  ubuntu:
    bionic: [libprocps6]
libpsl-dev:
  alpine: [libpsl-dev]
  debian: [libpsl-dev]
  fedora: [libpsl-devel]
  opensuse: [libpsl-devel]
  rhel: [libpsl-devel]
  ubuntu: [libpsl-dev]
libpt-dev:
  debian: [libpt-dev]
  fedora: [ptlib-devel]
  gentoo: [net-libs/ptlib]
  ubuntu: [libpt-dev]
libpthread-stubs0-dev:
  debian: [libpthread-stubs0-dev]
  ubuntu: [libpthread-stubs0-dev]
libpulse-dev:
  debian: [libpulse-dev]
  fedora: [pulseaudio-libs-devel]
  gentoo: [media-sound/pulseaudio]
  nixos: [pulseaudio]
  openembedded: [pulseaudio@openembedded-core]
  ubuntu: [libpulse-dev]
libqcustomplot-dev:
  arch: [qcustomplot]
  debian:
    bookworm: [libqcustomplot-dev]
    bullseye: [libqcustomplot-dev]
    buster: [libqcustomplot-dev]
    stretch: [libqcustomplot-dev]
  fedora: [qcustomplot-devel]
  gentoo: [dev-libs/qcustomplot]
  ubuntu: [libqcustomplot-dev]
libqd-dev:
  arch: [qd]
  debian: [libqd-dev]
  fedora: [qd-devel]
  gentoo: [sci-libs/qd]
  macports: [qd]
  ubuntu: [libqd-dev]
libqglviewer-dev-qt5:
  debian: [libqglviewer-dev-qt5]
  fedora: [libQGLViewer-qt5-devel]
  gentoo: [x11-libs/libQGLViewer]
  nixos: [libsForQt5.libqglviewer]
  openembedded: [qtbase@meta-qt5]
  rhel:
    '*': [libQGLViewer-qt5-devel]
    '7': null
  ubuntu: [libqglviewer-dev-qt5]
libqglviewer-qt4:
  debian:
    buster: [libqglviewer2-qt4]
    stretch: [libqglviewer2-qt4]
    wheezy: [libqglviewer-qt4-2]
  fedora: [libQGLViewer]
  gentoo: ['x11-libs/libQGLViewer:0/qt4-2']
  macports: [libQGLViewer]
  ubuntu:
    bionic: [libqglviewer2-qt4]
libqglviewer-qt4-dev:
  debian:
    buster: [libqglviewer-dev-qt4]
    stretch: [libqglviewer-dev-qt4]
    wheezy: [libqglviewer-qt4-dev]
  fedora: [libQGLViewer-devel]
  gentoo: ['x11-libs/libQGLViewer:0/qt4-2']
  ubuntu:
    bionic: [libqglviewer-dev-qt4]
libqglviewer2-qt5:
  debian:
    '*': [libqglviewer2-qt5t64]
    bookworm: [libqglviewer2-qt5]
  fedora: [libQGLViewer-qt5]
  gentoo: [x11-libs/libQGLViewer]
  nixos: [libsForQt5.libqglviewer]
  rhel:
    '*': [libQGLViewer-qt5]
    '7': null
  ubuntu:
    '*': [libqglviewer2-qt5t64]
    focal: [libqglviewer2-qt5]
    jammy: [libqglviewer2-qt5]
libqhull:
  arch: [qhull]
  debian: [libqhull-dev]
  fedora: [qhull-devel]
  freebsd: [qhull]
  gentoo: [media-libs/qhull]
  macports: [qhull]
  nixos: [qhull]
  openembedded: [qhull@meta-ros-common]
  opensuse: [qhull-devel]
  rhel: [qhull-devel]
  slackware: [qhull]
  ubuntu: [libqhull-dev]
libqmi-glib-dev:
  alpine: [libqmi-dev]
  arch: [libqmi]
  debian: [libqmi-glib-dev]
  fedora: [libqmi-devel]
  opensuse: [libqmi-devel]
  ubuntu: [libqmi-glib-dev]
libqrencode:
  arch: [qrencode]
  debian: [libqrencode3]
  fedora: [qrencode]
  gentoo: [media-gfx/qrencode]
  nixos: [qrencode]
  ubuntu: [libqrencode3]
libqrencode-dev:
  arch: [qrencode]
  debian: [libqrencode-dev]
  fedora: [qrencode-devel]
  gentoo: [media-gfx/qrencode]
  nixos: [qrencode]
  ubuntu: [libqrencode-dev]
libqt4:
  debian: [libqt4-dbus, libqt4-network, libqt4-script, libqt4-test, libqt4-xml, libqtcore4]
  fedora: [qt]
  freebsd: [qt4-corelib]
  gentoo: ['dev-qt/qtcore:4']
  macports: [qt4-mac]
  nixos: [qt4]
  opensuse: [libqt4]
  rhel:
    '7': [qt]
  ubuntu: [libqt4-dbus, libqt4-network, libqt4-script, libqt4-test, libqt4-xml, libqtcore4]
libqt4-dev:
  debian: [libqt4-dev]
  fedora: [qt-devel]
  freebsd: [qt4-corelib]
  gentoo: ['dev-qt/qtcore:4']
  macports: [qt4-mac]
  nixos: [qt4]
  opensuse: [libqt4-devel]
  rhel:
    '7': [qt-devel]
  ubuntu: [libqt4-dev]
libqt4-opengl:
  debian: [libqt4-opengl]
  fedora: [qt]
  gentoo: ['dev-qt/qtopengl:4']
  nixos: [qt4]
  rhel:
    '7': [qt]
  ubuntu: [libqt4-opengl]
libqt4-opengl-dev:
  debian: [libqt4-opengl-dev]
  fedora: [qt-devel]
  gentoo: ['dev-qt/qtopengl:4']
  macports: [qt4-mac]
  nixos: [qt4]
  opensuse: [libqt4-devel]
  rhel:
    '7': [qt-devel]
  ubuntu: [libqt4-opengl-dev]
libqt4-sql-psql:
  debian: [libqt4-sql-psql]
  fedora: [qt-postgresql]
  gentoo: ['dev-qt/qtsql:4']
  macports: [qt4-mac]
  nixos: [qt4]
  ubuntu: [libqt4-sql-psql]
libqt5-charts-dev:
  arch: [qt5-charts]
  debian: [libqt5charts5-dev]
  ubuntu: [libqt5charts5-dev]
libqt5-concurrent:
  arch: [qt5-base]
  debian:
    '*': [libqt5concurrent5t64]
    bookworm: [libqt5concurrent5]
  fedora: [qt5-qtbase]
  gentoo: ['dev-qt/qtconcurrent:5']
  nixos: [qt5.qtbase]
  openembedded: [qtbase@meta-qt5]
  opensuse: [libQt5Concurrent5]
  rhel: [qt5-qtbase]
  slackware: [qt5]
  ubuntu:
    '*': [libqt5concurrent5t64]
    focal: [libqt5concurrent5]
    jammy: [libqt5concurrent5]
libqt5-core:
  alpine: [qt5-qtbase]
  arch: [qt5-base]
  debian:
    '*': [libqt5core5t64]
    bookworm: [libqt5core5a]
  fedora: [qt5-qtbase]
  freebsd: [qt5-core]
  gentoo: ['dev-qt/qtcore:5']
  nixos: [qt5.qtbase]
  openembedded: [qtbase@meta-qt5]
  opensuse: [libQt5Core5]
  rhel: [qt5-qtbase]
  slackware: [qt5]
  ubuntu:
    '*': [libqt5core5t64]
    focal: [libqt5core5a]
    jammy: [libqt5core5a]
libqt5-datavisualization-dev:
  debian: [libqt5datavisualization5-dev]
  opensuse: [libQt5DataVisualization5-devel]
  rhel: [qt5-qtdatavis3d-devel]
  ubuntu: [libqt5datavisualization5-dev]
libqt5-gstreamer-dev:
  debian: [libqt5gstreamer-dev]
  ubuntu: [libqt5gstreamer-dev]
libqt5-gui:
  alpine: [qt5-qtbase]
  arch: [qt5-base]
  debian:
    '*': [libqt5gui5t64]
    bookworm: [libqt5gui5]
  fedora: [qt5-qtbase-gui]
  freebsd: [qt5-gui]
  gentoo: ['dev-qt/qtgui:5']
  nixos: [qt5.qtbase]
  openembedded: [qtbase@meta-qt5]
  opensuse: [libQt5Gui5]
  rhel: [qt5-qtbase-gui]
  slackware: [qt5]
  ubuntu:
    '*': [libqt5gui5t64]
    focal: [libqt5gui5]
    jammy: [libqt5gui5]
libqt5-multimedia:
  arch: [qt5-multimedia]
  debian: [libqt5multimedia5]
  fedora: [qt5-qtmultimedia]
  nixos: [qt5.qtmultimedia]
  rhel: [qt5-qtmultimedia]
  ubuntu: [libqt5multimedia5]
libqt5-network:
  arch: [qt5-base]
  debian:
    '*': [libqt5network5t64]
    bookworm: [libqt5network5]
  fedora: [qt5-qtbase]
  freebsd: [qt5-network]
  gentoo: ['dev-qt/qtnetwork:5']
  nixos: [qt5.qtbase]
  openembedded: [qtbase@meta-qt5]
  opensuse: [libQt5Network5]
  ubuntu:
    '*': [libqt5network5t64]
    focal: [libqt5network5]
    jammy: [libqt5network5]
libqt5-opengl:
  alpine: [qt5-qtbase-dev]
  arch: [qt5-base]
  debian:
    '*': [libqt5opengl5t64]
    bookworm: [libqt5opengl5]
  fedora: [qt5-qtbase]
  freebsd: [qt5-opengl]
  gentoo: ['dev-qt/qtopengl:5']
  nixos: [qt5.qtbase]
  openembedded: [qtbase@meta-qt5]
  opensuse: [libQt5OpenGL5]
  rhel: [qt5-qtbase]
  slackware: [qt5]
  ubuntu:
    '*': [libqt5opengl5t64]
    focal: [libqt5opengl5]
    jammy: [libqt5opengl5]
libqt5-opengl-dev:
  arch: [qt5-base]
  debian: [libqt5opengl5-dev]
  fedora: [qt5-qtbase-devel]
  freebsd: [qt5-opengl]
  gentoo: ['dev-qt/qtopengl:5']
  nixos: [qt5.qtbase]
  openembedded: [qtbase@meta-qt5]
  opensuse: [libQt5OpenGL-devel]
  rhel: [qt5-qtbase-devel]
  slackware: [qt5]
  ubuntu: [libqt5opengl5-dev]
libqt5-printsupport:
  arch: [qt5-base]
  debian:
    '*': [libqt5printsupport5t64]
    bookworm: [libqt5printsupport5]
  fedora: [qt5-qtbase]
  freebsd: [qt5-printsupport]
  gentoo: ['dev-qt/qtprintsupport:5']
  nixos: [qt5.qtbase]
  ubuntu:
    '*': [libqt5printsupport5t64]
    focal: [libqt5printsupport5]
    jammy: [libqt5printsupport5]
libqt5-qml:
  arch: [qt5-declarative]
  debian: [libqt5qml5]
  fedora: [qt5-qtdeclarative]
  gentoo: ['dev-qt/qtdeclarative:5']
  nixos: [qt5.qtdeclarative]
  openembedded: [qtdeclarative@meta-qt5]
  rhel: [qt5-qtdeclarative]
  ubuntu: [libqt5qml5]
libqt5-quick:
  arch: [qt5-declarative]
  debian: [libqt5quick5]
  fedora: [qt5-qtdeclarative]
  gentoo: ['dev-qt/qtdeclarative:5']
  nixos: [qt5.qtdeclarative]
  openembedded: [qtdeclarative@meta-qt5]
  rhel: [qt5-qtdeclarative]
  ubuntu: [libqt5quick5]
libqt5-serialport:
  alpine: [qt5-qtserialport]
  arch: [qt5-serialport]
  debian: [libqt5serialport5]
  fedora: [qt5-qtserialport]
  freebsd: [qt5-serialport]
  gentoo: ['dev-qt/qtserialport:5']
  nixos: [qt5.qtserialport]
  ubuntu: [libqt5serialport5]
libqt5-serialport-dev:
  alpine: [qt5-qtserialport-dev]
  arch: [qt5-serialport]
  debian: [libqt5serialport5-dev]
  fedora: [qt5-qtserialport]
  gentoo: ['dev-qt/qtserialport:5']
  ubuntu: [libqt5serialport5-dev]
libqt5-sql:
  arch: [qt5-base]
  debian:
    '*': [libqt5sql5t64]
    bookworm: [libqt5sql5]
  fedora: [qt5-qtbase]
  freebsd: [qt5-sql]
  gentoo: ['dev-qt/qtsql:5']
  nixos: [qt5.qtbase]
  ubuntu:
    '*': [libqt5sql5t64]
    focal: [libqt5sql5]
    jammy: [libqt5sql5]
libqt5-svg:
  arch: [qt5-svg]
  debian: [libqt5svg5]
  fedora: [qt5-qtsvg]
  freebsd: [qt5-svg]
  gentoo: ['dev-qt/qtsvg:5']
  nixos: [qt5.qtsvg]
  openembedded: [qtsvg@meta-qt5]
  opensuse: [libqt5-qtsvg]
  rhel: [qt5-qtsvg]
  ubuntu: [libqt5svg5]
libqt5-svg-dev:
  arch: [qt5-svg]
  debian: [libqt5svg5-dev]
  fedora: [qt5-qtsvg-devel]
  freebsd: [qt5-svg]
  gentoo: ['dev-qt/qtsvg:5']
  nixos: [qt5.qtsvg]
  openembedded: [qtsvg@meta-qt5]
  opensuse: [libqt5-qtsvg-devel]
  rhel: [qt5-qtsvg-devel]
  ubuntu: [libqt5svg5-dev]
libqt5-websockets-dev:
  arch: [qt5-websockets]
  debian: [libqt5websockets5-dev]
  fedora: [qt5-qtwebsockets-devel]
  gentoo: ['dev-qt/qtwebsockets:5']
  nixos: [qt5.qtwebsockets]
  openembedded: [qtwebsockets@meta-qt5]
  rhel: [qt5-qtwebsockets-devel]
  ubuntu: [libqt5websockets5-dev]
libqt5-widgets:
  alpine: [qt5-qtbase-dev]
  arch: [qt5-base]
  debian:
    '*': [libqt5widgets5t64]
    bookworm: [libqt5widgets5]
  fedora: [qt5-qtbase]
  freebsd: [qt5-widgets]
  gentoo: ['dev-qt/qtwidgets:5']
  nixos: [qt5.qtbase]
  openembedded: [qtbase@meta-qt5]
  opensuse: [libQt5Widgets5]
  rhel: [qt5-qtbase]
  slackware: [qt5]
  ubuntu:
    '*': [libqt5widgets5t64]
    focal: [libqt5widgets5]
    jammy: [libqt5widgets5]
libqt5-xml:
  arch: [qt5-base]
  debian:
    '*': [libqt5xml5t64]
    bookworm: [libqt5xml5]
  nixos: [qt5.qtbase]
  ubuntu:
    '*': [libqt5xml5t64]
    focal: [libqt5xml5]
    jammy: [libqt5xml5]
libqt5multimedia5-plugins:
  arch: [qt5-multimedia]
  debian: [libqt5multimedia5-plugins]
  fedora: [qt5-qtmultimedia]
  nixos: [qt5.qtmultimedia]
  openembedded: [qtmultimedia@meta-qt5]
  ubuntu: [libqt5multimedia5-plugins]
libqt5x11extras5-dev:
  arch: [qt5-x11extras]
  debian: [libqt5x11extras5-dev]
  fedora: [qt5-qtx11extras-devel]
  freebsd: [qt5-x11extras]
  gentoo: ['dev-qt/qtx11extras:5']
  nixos: [qt5.qtx11extras]
  openembedded: [qtx11extras@meta-qt5]
  rhel: [qt5-qtx11extras-devel]
  ubuntu: [libqt5x11extras5-dev]
libqt6-core:
  alpine: [qt6-qtbase]
  arch: [qt6-base]
  debian:
    '*': [libqt6core6t64]
    bookworm: [libqt6core6]
  fedora: [qt6-qtbase]
  gentoo: ['dev-qt/qtcore:6']
  nixos: [qt6.qtbase]
  openembedded: [qtbase@meta-qt6]
  opensuse:
    '*': [libQt6Core6]
    '15.2': null
  rhel:
    '*': [qt6-qtbase]
    '8': null
  slackware: [qt6]
  ubuntu:
    '*': [libqt6core6t64]
    'focal': null
    'jammy': [libqt6core6]
libqt6-gui:
  alpine: [qt6-qtbase]
  arch: [qt6-base]
  debian: [libqt6gui6]
  fedora: [qt6-qtbase-gui]
  gentoo: ['dev-qt/qtgui:6']
  nixos: [qt6.qtbase]
  openembedded: [qtbase@meta-qt6]
  rhel:
    '*': [qt6-qtbase-gui]
    '8': null
  slackware: [qt6]
  ubuntu:
    '*': [libqt6gui6]
    'focal': null
    'noble': [libqt6gui6t64]
libqt6-multimedia:
  arch: [qt6-multimedia]
  debian: [libqt6multimedia6]
  fedora: [qt6-qtmultimedia]
  nixos: [qt6.qtmultimedia]
  rhel:
    '*': [qt6-qtmultimedia]
    '8': null
  ubuntu:
    '*': [libqt6multimedia6]
    'focal': null
libqt6-opengl:
  alpine: [qt6-qtbase]
  arch: [qt6-base]
  debian: [libqt6opengl6]
  fedora: [qt6-qtbase]
  nixos: [qt6.qtbase]
  openembedded: [qtbase@meta-qt6]
  rhel:
    '*': [qt6-qtbase]
    '8': null
  ubuntu:
    '*': [libqt6opengl6]
    'focal': null
    'noble': [libqt6opengl6t64]
libqt6-opengl-dev:
  arch: [qt6-base]
  debian: [qt6-base-dev]
  fedora: [qt6-qtbase-devel]
  nixos: [qt6.qtbase]
  openembedded: [qtbase@meta-qt6]
  rhel:
    '*': [qt6-qtbase-devel]
    '8': null
  ubuntu:
    '*': [qt6-base-dev]
    'focal': null
libqt6-qml:
  arch: [qt6-declarative]
  debian: [libqt6qml6]
  fedora: [qt6-qtdeclarative]
  gentoo: ['dev-qt/qtdeclarative:6']
  nixos: [qt6.qtdeclarative]
  openembedded: [qtdeclarative@meta-qt6]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [libqt6qml6]
    'focal': null
libqt6-quick:
  arch: [qt6-declarative]
  debian: [libqt6quick6]
  fedora: [qt6-qtdeclarative]
  gentoo: ['dev-qt/qtdeclarative:6']
  nixos: [qt6.qtdeclarative]
  openembedded: [qtdeclarative@meta-qt6]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [libqt6quick6]
    'focal': null
libqt6-websockets:
  alpine: [qt6-qtwebsockets]
  arch: [qt6-websockets]
  debian: [libqt6websockets6]
  fedora: [qt6-qtwebsockets]
  gentoo: ['dev-qt/qtwebsockets:6']
  nixos: [qt6.qtwebsockets]
  openembedded: [qtwebsockets@meta-qt6]
  opensuse:
    '*': [libQt6WebSockets6]
    '15.2': null
  osx:
    homebrew:
      packages: [qtwebsockets]
  rhel:
    '*': [qt6-qtwebsockets]
    '8': null
  slackware: [qt6]
  ubuntu:
    '*': [libqt6websockets6]
    'focal': null
libqt6-widgets:
  alpine: [qt6-qtbase]
  arch: [qt6-base]
  debian: [libqt6widgets6]
  fedora: [qt6-qtbase]
  nixos: [qt6.qtbase]
  openembedded: [qtbase@meta-qt6]
  rhel:
    '*': [qt6-qtbase]
    '8': null
  ubuntu:
    '*': [libqt6widgets6]
    'focal': null
    'noble': [libqt6widgets6t64]
libqt6bluetooth6:
  alpine: [qt6-qtconnectivity]
  arch: [qt6-connectivity]
  debian: [libqt6bluetooth6]
  fedora: [qt6-qtconnectivity]
  gentoo: ['dev-qt/qtconnectivity:6']
  rhel:
    '*': [qt6-qtconnectivity]
    '8': null
  ubuntu:
    '*': [libqt6bluetooth6]
    'focal': null
libqt6gui6t64:
  arch: [qt6-base]
  debian: [libqt6gui6]
  fedora: [qt6-qtbase-gui]
  nixos: [qt6.qtbase]
  openembedded: [qtbase@meta-qt6]
  rhel:
    '*': [qt6-qtbase-gui]
    '8': null
  ubuntu:
    '*': [libqt6gui6]
    'focal': null
    'jammy': [libqt6gui6]
    'noble': [libqt6gui6t64]
libqt6opengl6t64:
  alpine: [qt6-qtbase]
  arch: [qt6-base]
  debian: [libqt6opengl6]
  fedora: [qt6-qtbase]
  nixos: [qt6.qtbase]
  openembedded: [qtbase@meta-qt6]
  rhel:
    '*': [qt6-qtbase]
    '8': null
  ubuntu:
    '*': [libqt6opengl6]
    'focal': null
    'jammy': [libqt6opengl6]
    'noble': [libqt6opengl6t64]
libqt6statemachine6:
  arch: [qt6-scxml]
  debian: [libqt6statemachine6]
  nixos: [qt6.qtscxml]
  rhel:
    '*': [qt6-qtscxml-devel]
    '8': null
  ubuntu:
    '*': [libqt6statemachine6]
    'focal': null
libqt6svg6:
  alpine: [qt6-qtsvg]
  arch: [qt6-svg]
  debian: [libqt6svg6]
  fedora: [qt6-qtsvg]
  gentoo: ['dev-qt/qtsvg:6']
  nixos: [qt6.qtsvg]
  openembedded: [qtsvg@meta-qt6]
  rhel:
    '*': [qt6-qtsvg-devel]
    '8': null
  ubuntu:
    '*': [libqt6svg6]
    'focal': null
libqt6widgets6t64:
  arch: [qt6-base]
  debian: [libqt6widgets6]
  fedora: [qt6-qtbase-gui]
  nixos: [qt6.qtbase]
  openembedded: [qtbase@meta-qt6]
  rhel:
    '*': [qt6-qtbase]
    '8': null
  ubuntu:
    '*': [libqt6widgets6]
    'focal': null
    'jammy': [libqt6widgets6]
    'noble': [libqt6widgets6t64]
libqtcore:
  alpine: [qt6-qtbase]
  arch: [qt6-base]
  debian:
    '*': [libqt6core6t64]
    bookworm: [libqt6core6]
  fedora: [qt6-qtbase]
  gentoo: ['dev-qt/qtcore:6']
  nixos: [qt5or6.qtbase]
  openembedded: [qtbase@meta-qt6]
  opensuse:
    '*': [libQt6Core6]
    '15.2': null
  rhel:
    '*': [qt6-qtbase]
    '8': [qt5-qtbase]
    '9': [qt5-qtbase]
  slackware: [qt6]
  ubuntu:
    '*': [libqt6core6t64]
    focal: null
    jammy: [libqt5core5a]
    noble: [libqt5core5t64]
libqtgui:
  alpine: [qt6-qtbase]
  arch: [qt6-base]
  debian: [libqt6gui6]
  fedora: [qt6-qtbase-gui]
  freebsd: [qt6-gui]
  gentoo: ['dev-qt/qtgui:6']
  nixos: [qt5or6.qtbase]
  openembedded: [qtbase@meta-qt6]
  rhel:
    '*': [qt6-qtbase-gui]
    '8': [qt5-qtbase-gui]
    '9': [qt5-qtbase-gui]
  slackware: [qt6]
  ubuntu:
    '*': [libqt6gui6]
    'focal': null
    'jammy': [libqt5gui5]
    'noble': [libqt5gui5t64]
libqtgui4:
  debian: [libqtgui4]
  fedora: [qt-x11]
  gentoo: ['dev-qt/qtgui:4']
  nixos: [qt4]
  rhel:
    '7': [qt-x11]
  ubuntu: [libqtgui4]
libqtopengl:
  alpine: [qt6-qtbase]
  arch: [qt6-base]
  debian: [libqt6opengl6]
  fedora: [qt6-qtbase]
  nixos: [qt5or6.qtbase]
  openembedded: [qtbase@meta-qt6]
  rhel:
    '*': [qt6-qtbase]
    '8': [qt5-qtbase]
    '9': [qt5-qtbase]
  ubuntu:
    '*': [libqt6opengl6]
    'focal': null
    'jammy': [libqt5opengl5]
    'noble': [libqt5opengl5t64]
libqtsvg:
  alpine: [qt6-qtsvg]
  arch: [qt6-svg]
  debian: [libqt6svg6]
  fedora: [qt6-qtsvg]
  gentoo: ['dev-qt/qtsvg:6']
  nixos: [qt5or6.qtsvg]
  openembedded: [qtsvg@meta-qt6]
  rhel:
    '*': [qt6-qtsvg]
    '8': [qt5-qtsvg]
    '9': [qt5-qtsvg]
  ubuntu:
    '*': [libqt6svg6]
    'focal': null
    'jammy': [libqt5svg5]
    'noble': [libqt5svg5]
    'resolute': [libqt6svg6, qt6-svg-plugins]
libqtwebkit-dev:
  debian: [libqtwebkit-dev]
  fedora: [qtwebkit-devel]
  gentoo: [dev-qt/qtwebkit]
  nixos: [qt5.qtwebkit]
  openembedded: [qtwebkit@meta-qt5]
  ubuntu: [libqtwebkit-dev]
libqtwidgets:
  arch: [qt6-base]
  debian: [libqt6widgets6]
  fedora: [qt6-qtbase-gui]
  nixos: [qt5or6.qtbase]
  openembedded: [qtbase@meta-qt6]
  rhel:
    '*': [qt6-qtbase]
    '8': [qt5-qtbase]
    '9': [qt5-qtbase]
  ubuntu:
    '*': [libqt6widgets6]
    'focal': null
    'jammy': [libqt5widgets5]
    'noble': [libqt5widgets5t64]
libquazip1-qt5-dev:
  debian: [libquazip1-qt5-dev]
  fedora: [quazip-qt5-devel]
  ubuntu:
    '*': [libquazip1-qt5-dev]
    focal: [libquazip5-dev]
    jammy: [libquazip5-dev]
libqwt-qt5-dev:
  arch: [qwt]
  debian: [libqwt-qt5-dev]
  fedora: [qwt-qt5-devel]
  gentoo: ['x11-libs/qwt:6']
  nixos: [libsForQt5.qwt]
  openembedded: [qwt-qt5@meta-qt5]
  rhel:
    '*': [qwt-qt5-devel]
    '7': null
  ubuntu:
    '*': [libqwt-qt5-dev]
libqwt5-qt4-dev:
  debian: [libqwt5-qt4-dev]
  fedora: [qwt-devel]
  gentoo: ['x11-libs/qwt:5[qt4]']
  ubuntu: [libqwt5-qt4-dev]
libqwt6:
  arch: [qwt]
  debian: [libqwt-dev]
  fedora: [qwt-devel]
  gentoo: ['x11-libs/qwt:6']
  nixos: [libsForQt5.qwt]
  ubuntu: [libqwt-dev]
libqwtplot3d-qt4-dev:
  debian: [libqwtplot3d-qt4-dev]
  fedora: [qwtplot3d-qt4-devel]
  gentoo: [x11-libs/qwtplot3d]
  ubuntu: [libqwtplot3d-qt4-dev]
librabbitmq-dev:
  arch: [librabbitmq-c]
  debian: [librabbitmq-dev]
  fedora: [librabbitmq-devel]
  rhel: [librabbitmq-devel]
  ubuntu: [librabbitmq-dev]
librapidxml-dev:
  debian: [librapidxml-dev]
  fedora: [rapidxml-devel]
  ubuntu: [librapidxml-dev]
libraw1394:
  arch:
    pacman:
      packages: [libraw1394]
  debian: [libraw1394-11]
  fedora: [libraw1394]
  gentoo: [sys-libs/libraw1394]
  nixos: [libraw1394]
  openembedded: [libraw1394@meta-oe]
  ubuntu: [libraw1394-11]
libraw1394-dev:
  arch:
    pacman:
      packages: [libraw1394]
  debian: [libraw1394-dev]
  fedora: [libraw1394-devel]
  gentoo: [sys-libs/libraw1394]
  nixos: [libraw1394]
  openembedded: [libraw1394@meta-oe]
  rhel: [libraw1394-devel]
  ubuntu: [libraw1394-dev]
librdkafka-dev:
  arch: [librdkafka]
  debian: [librdkafka-dev]
  fedora: [librdkafka-devel]
  gentoo: [dev-libs/librdkafka]
  nixos: [rdkafka]
  openembedded: [librdkafka@meta-oe]
  ubuntu: [librdkafka-dev]
libre2-dev:
  alpine: [re2]
  arch: [re2]
  debian: [libre2-dev]
  fedora: [re2-devel]
  gentoo: [dev-libs/re2]
  nixos: [re2]
  opensuse: [re2-devel]
  osx:
    homebrew:
      packages: [re2]
  rhel: [re2-devel]
  ubuntu: [libre2-dev]
libreadline:
  arch: [readline]
  debian: [libreadline-dev]
  fedora: [readline]
  gentoo: [sys-libs/readline]
  macports: [readline]
  nixos: [readline]
  openembedded: [readline@openembedded-core]
  rhel: [readline]
  ubuntu: [libreadline-dev]
libreadline-dev:
  arch: [readline]
  debian: [libreadline-dev]
  fedora: [readline-devel]
  gentoo: [sys-libs/readline]
  macports: [readline]
  nixos: [readline]
  openembedded: [readline@openembedded-core]
  ubuntu: [libreadline-dev]
libreadline-java:
  debian: [libreadline-java]
  gentoo: [dev-java/libreadline-java]
  ubuntu: [libreadline-java]
librocksdb-dev:
  alpine: [rocksdb-dev]
  debian: [librocksdb-dev]
  fedora: [rocksdb-devel]
  rhel: [rocksdb-devel]
  ubuntu: [librocksdb-dev]
librtaudio-dev:
  arch: [rtaudio]
  debian: [librtaudio-dev]
  fedora: [rtaudio-devel]
  gentoo: [media-libs/rtaudio]
  macports: [rtaudio]
  nixos: [rtaudio]
  opensuse: [rtaudio-devel]
  ubuntu: [librtaudio-dev]
libsecp256k1-dev:
  arch: [libsecp256k1]
  debian: [libsecp256k1-dev]
  fedora: [libsecp256k1-devel]
  ubuntu: [libsecp256k1-dev]
libsensors4-dev:
  arch: [lm_sensors]
  debian: [libsensors4-dev]
  fedora: [lm_sensors-devel]
  gentoo: ['sys-apps/lm_sensors:0']
  nixos: [lm_sensors]
  openembedded: [lmsensors@meta-oe]
  opensuse: [libsensors4-devel]
  rhel: [lm_sensors-devel]
  ubuntu: [libsensors4-dev]
libserial-dev:
  debian: [libserial-dev]
  ubuntu: [libserial-dev]
libserialport-dev:
  alpine: [libserialport-dev]
  arch: [libserialport]
  debian: [libserialport-dev]
  fedora: [libserialport-devel]
  gentoo: [dev-libs/libserialport]
  opensuse: [libserialport-devel]
  osx:
    homebrew:
      packages: [libserialport]
  rhel:
    '*': [libserialport-devel]
    '8': null
  ubuntu: [libserialport-dev]
libshaderc-dev:
  alpine: [shaderc-dev]
  arch: [shaderc]
  debian:
    '*': [libshaderc-dev]
    bullseye: null
  fedora: [libshaderc-devel]
  gentoo: [media-libs/shaderc]
  nixos: [shaderc]
  openembedded: [shaderc@openembedded-core]
  opensuse: [shaderc-devel]
  rhel:
    '*': [libshaderc-devel]
    '8': null
  ubuntu:
    '*': [libshaderc-dev]
    focal: null
    jammy: null
libsimage-dev:
  debian: [libsimage-dev]
  gentoo: [media-libs/simage]
  ubuntu: [libsimage-dev]
libsimpleini-dev:
  debian: [libsimpleini-dev]
  fedora: [simpleini-devel]
  nixos: [simpleini]
  ubuntu: [libsimpleini-dev]
libsndfile1-dev:
  arch: [libsndfile]
  debian: [libsndfile1-dev]
  fedora: [libsndfile-devel]
  gentoo: [media-libs/libsndfile]
  nixos: [libsndfile]
  openembedded: [libsndfile1@openembedded-core]
  rhel: [libsndfile-devel]
  ubuntu: [libsndfile1-dev]
libsocketcan-dev:
  debian: [libsocketcan-dev]
  fedora: [libsocketcan-devel]
  opensuse: [libsocketcan-devel]
  rhel:
    '*': null
    '8': [libsocketcan-devel]
    '9': [libsocketcan-devel]
  ubuntu: [libsocketcan-dev]
libsodium-dev:
  alpine: [libsodium-dev]
  arch: [libsodium]
  debian: [libsodium-dev]
  fedora: [libsodium-devel]
  gentoo: [libsodium]
  openembedded: [libsodium@meta-oe]
  opensuse: [libsodium-devel]
  rhel: [libsodium-devel]
  ubuntu: [libsodium-dev]
libsoqt4-dev:
  arch: [soqt]
  debian: [libsoqt4-dev]
  fedora: [SoQt-devel]
  gentoo: [media-libs/SoQt]
  ubuntu: [libsoqt4-dev]
libsoundio-dev:
  alpine: [libsoundio]
  debian: [libsoundio-dev]
  fedora: [libsoundio]
  gentoo: [libsoundio]
  macports: [libsoundio]
  nixos: [libsoundio]
  ubuntu: [libsoundio-dev]
libsoup-3.0-dev:
  alpine: [libsoup3-dev]
  arch: [libsoup3]
  debian: [libsoup-3.0-dev]
  fedora: [libsoup3-devel]
  gentoo: ['net-libs/libsoup:3.0']
  nixos: [libsoup_3]
  openembedded: [libsoup@openembedded-core]
  opensuse:
    '*': [libsoup-3.0-dev]
    '15.2': null
  osx:
    homebrew:
      packages: [libsoup]
  rhel:
    '*': [libsoup3]
    '8': null
    '9': null
  slackware: [libsoup3]
  ubuntu:
    '*': [libsoup-3.0-dev]
    'focal': null
libsoup2-dev:
  alpine: [libsoup-dev]
  arch: [libsoup]
  debian: [libsoup2.4-dev]
  fedora: [libsoup-devel]
  gentoo: [net-libs/libsoup-2.4]
  macports: [libsoup@2]
  nixos: [libsoup]
  opensuse: [libsoup-2_4-1]
  ubuntu: [libsoup2.4-dev]
libspatialindex-dev:
  arch: [spatialindex]
  debian: [libspatialindex-dev]
  fedora: [spatialindex-devel]
  nixos: [libspatialindex]
  ubuntu: [libspatialindex-dev]
libspatialite:
  arch: [libspatialite]
  debian:
    '*': [libsqlite3-mod-spatialite]
  fedora: [libspatialite]
  gentoo: ['dev-db/spatialite:0']
  nixos: [libspatialite]
  openembedded: [libspatialite@meta-oe]
  ubuntu:
    '*': [libsqlite3-mod-spatialite]
libspnav-dev:
  arch: [libspnav]
  debian: [libspnav-dev, libx11-dev]
  fedora: [libspnav-devel, libX11-devel]
  gentoo: [dev-libs/libspnav]
  nixos: [libspnav, libx11]
  rhel: [libspnav-devel, libX11-devel]
  ubuntu: [libspnav-dev, libx11-dev]
libsqlite3-dev:
  alpine: [sqlite-dev]
  arch: [sqlite]
  debian: [libsqlite3-dev]
  fedora: [libsq3-devel]
  freebsd: [sqlite3]
  gentoo: ['dev-db/sqlite:3']
  nixos: [sqlite]
  openembedded: [sqlite3@openembedded-core]
  rhel: [libsq3-devel]
  ubuntu: [libsqlite3-dev]
libsrtp0-dev:
  arch: [libsrtp]
  debian: [libsrtp0-dev]
  fedora: [libsrtp-devel]
  gentoo: ['net-libs/libsrtp:0']
  ubuntu: [libsrtp0-dev]
libssh-dev:
  arch: [libssh]
  debian: [libssh-dev]
  fedora: [libssh-devel]
  gentoo: [net-libs/libssh]
  nixos: [libssh]
  openembedded: [libssh@meta-oe]
  ubuntu: [libssh-dev]
libssh2:
  arch: [libssh2]
  debian:
    '*': [libssh2-1t64]
    bookworm: [libssh2-1]
  fedora: [libssh2]
  gentoo: [net-libs/libssh2]
  nixos: [libssh2]
  openembedded: [libssh2@openembedded-core]
  ubuntu:
    '*': [libssh2-1t64]
    focal: [libssh2-1]
    jammy: [libssh2-1]
libssh2-dev:
  arch: [libssh2]
  debian: [libssh2-1-dev]
  fedora: [libssh2-devel]
  gentoo: [net-libs/libssh2]
  nixos: [libssh2]
  openembedded: [libssh2@openembedded-core]
  ubuntu: [libssh2-1-dev]
libssl-dev:
  alpine: [libressl-dev]
  arch: [openssl]
  debian: [libssl-dev]
  fedora: [openssl-devel, openssl-devel-engine]
  freebsd: [openssl]
  gentoo: [dev-libs/openssl]
  nixos: [openssl]
  openembedded: [openssl@openembedded-core]
  opensuse: [libopenssl-devel]
  rhel: [openssl-devel]
  ubuntu: [libssl-dev]
libstdc++5:
  debian: [libstdc++5]
  freebsd: [builtin]
  gentoo: [virtual/libstdc++]
  opensuse: [libstdc++33]
  ubuntu: [libstdc++5]
libstdc++6:
  arch: [gcc-libs]
  debian: [libstdc++6]
  fedora: [libstdc++]
  nixos: []
  ubuntu: [libstdc++6]
libsvm-dev:
  arch: [libsvm]
  debian: [libsvm-dev]
  fedora: [libsvm-devel]
  gentoo: [sci-libs/libsvm]
  nixos: [libsvm]
  ubuntu: [libsvm-dev]
libsvm3:
  arch: [libsvm]
  debian: [libsvm3]
  fedora: [libsvm]
  gentoo: [=sci-libs/libsvm-3*]
  nixos: [libsvm]
  ubuntu: [libsvm3]
libsvn-dev:
  arch: [subversion]
  debian: [libsvn-dev]
  fedora: [subversion-devel]
  ubuntu: [libsvn-dev]
libswscale-dev:
  arch: [ffmpeg]
  debian: [libswscale-dev]
  fedora: [libswscale-free-devel]
  gentoo: [virtual/ffmpeg]
  nixos: [ffmpeg]
  rhel:
    '*': [libswscale-free-devel]
    '8': null
  ubuntu: [libswscale-dev]
libsystemd-dev:
  arch: [systemd-libs]
  debian: [libsystemd-dev]
  fedora: [systemd-devel]
  nixos: [systemd]
  openembedded: [systemd@openembedded-core]
  ubuntu:
    '*': [libsystemd-dev]
libtaskflow-cpp-dev:
  debian:
    '*': [libtaskflow-cpp-dev]
    bookworm: null
    bullseye: null
  fedora: [taskflow-devel]
  freebsd: [taskflow]
  gentoo: [dev-cpp/taskflow]
  nixos: [taskflow]
  openembedded: [taskflow@meta-ros1-noetic]
  osx:
    homebrew:
      packages: [taskflow]
  ubuntu:
    '*': [libtaskflow-cpp-dev]
    focal: null
    jammy: null
libtclap-dev:
  arch: [tclap]
  debian: [libtclap-dev]
  fedora: [tclap]
  gentoo: [dev-cpp/tclap]
  macports: [tclap]
  nixos: [tclap]
  openembedded: [tclap@meta-oe]
  ubuntu: [libtclap-dev]
libtesseract:
  arch: [tesseract]
  debian: [libtesseract-dev]
  fedora: [tesseract-devel]
  gentoo: [app-text/tesseract]
  nixos: [tesseract]
  openembedded: [tesseract@meta-oe]
  ubuntu: [libtesseract-dev]
libtheora:
  arch: [libtheora]
  debian: [libtheora-dev]
  fedora: [libtheora-devel]
  freebsd: [libtheora]
  gentoo: [media-libs/libtheora]
  macports: [libtheora]
  nixos: [libtheora]
  openembedded: [libtheora@openembedded-core]
  opensuse: [libtheora-devel]
  rhel: [libtheora-devel]
  slackware:
    slackpkg:
      packages: [libtheora]
  ubuntu: [libtheora-dev]
libtiff-dev:
  arch: [libtiff]
  debian: [libtiff-dev]
  fedora: [libtiff]
  freebsd: [tiff]
  gentoo: [media-libs/tiff]
  macports: [tiff]
  nixos: [libtiff]
  openembedded: [tiff@openembedded-core]
  opensuse: [libtiff-devel]
  slackware:
    slackpkg:
      packages: [libtiff]
  ubuntu: [libtiff-dev]
libtiff4-dev:
  arch: [libtiff]
  debian: [libtiff4-dev]
  fedora: [libtiff-devel]
  gentoo: ['media-libs/tiff:0']
  macports: [tiff]
  nixos: [libtiff]
  ubuntu: [libtiff4-dev]
libtins-dev:
  alpine: [libtins-dev]
  debian: [libtins-dev]
  fedora: [libtins-devel]
  nixos: [libtins]
  opensuse: [libtins-devel]
  rhel:
    '*': [libtins-devel]
    '8': null
  ubuntu: [libtins-dev]
libtool:
  arch: [libtool]
  debian: [libtool, libltdl-dev, libtool-bin]
  fedora: [libtool, libtool-ltdl-devel]
  freebsd: [libtool]
  gentoo: [dev-build/libtool]
  macports: [libtool]
  nixos: [libtool]
  openembedded: [libtool@openembedded-core]
  opensuse: [libtool, libltdl7]
  rhel: [libtool, libtool-ltdl-devel]
  slackware: [libtool]
  ubuntu: [libtool, libltdl-dev, libtool-bin]
libttspico:
  debian:
    '*': [libttspico-dev, libttspico-data, libttspico-utils, libttspico0t64]
    bookworm: [libttspico-dev, libttspico-data, libttspico-utils, libttspico0]
  ubuntu:
    '*': [libttspico-dev, libttspico-data, libttspico-utils, libttspico0t64]
    focal: [libttspico-dev, libttspico-data, libttspico-utils, libttspico0]
    jammy: [libttspico-dev, libttspico-data, libttspico-utils, libttspico0]
libturbojpeg:
  arch: [libjpeg-turbo]
  debian:
    '*': [libturbojpeg0-dev]
  fedora: [libjpeg-turbo-devel, turbojpeg-devel]
  freebsd: [libjpeg-turbo]
  gentoo: [media-libs/libjpeg-turbo]
  nixos: [libjpeg_turbo]
  openembedded: [libjpeg-turbo@openembedded-core]
  opensuse: [libturbojpeg0, libjpeg8-devel]
  rhel: [libjpeg-turbo-devel, turbojpeg-devel]
  ubuntu:
    '*': [libturbojpeg0-dev]
libtweeny-dev:
  alpine: [tweeny]
  debian: [libtweeny-dev]
  fedora: [tweeny-devel]
  freebsd: [tweeny]
  nixos: [tweeny]
  ubuntu: [libtweeny-dev]
libudev-dev:
  arch: [systemd]
  debian: [libudev-dev]
  fedora: [systemd-devel]
  gentoo: [virtual/libudev]
  nixos: [udev]
  openembedded: [udev@openembedded-core]
  rhel: [systemd-devel]
  ubuntu: [libudev-dev]
libunittest++:
  arch: [unittestpp]
  debian: [libunittest++-dev]
  fedora: [unittest-cpp-devel]
  gentoo: [dev-libs/unittest++]
  macports: [unittest-cpp]
  rhel: [unittest-cpp-devel]
  ubuntu: [libunittest++-dev]
libunwind:
  arch: [libunwind]
  debian:
    '*': [libunwind8]
    wheezy: [libunwind7]
  fedora: [libunwind]
  gentoo: [sys-libs/libunwind]
  nixos: [libunwind]
  openembedded: [libunwind@openembedded-core]
  ubuntu:
    '*': [libunwind8]
libunwind-dev:
  arch: [libunwind]
  debian:
    buster: [libunwind8-dev]
    stretch: [libunwind8-dev]
    wheezy: [libunwind7-dev]
  fedora: [libunwind-devel]
  gentoo: [sys-libs/libunwind]
  nixos: [libunwind]
  openembedded: [libunwind@openembedded-core]
  ubuntu:
    '*': [libunwind-dev]
liburdfdom-dev:
  debian: [liburdfdom-dev]
  fedora: [urdfdom-devel]
  freebsd: [ros-urdfdom]
  gentoo: [dev-libs/urdfdom]
  nixos: [urdfdom]
  openembedded: [urdfdom@meta-ros1]
  opensuse: [urdfdom-devel]
  rhel: [urdfdom-devel]
  slackware: [urdfdom]
  ubuntu: [liburdfdom-dev]
liburdfdom-headers-dev:
  arch: [urdfdom-headers]
  debian: [liburdfdom-headers-dev]
  fedora: [urdfdom-headers-devel]
  freebsd: [ros-urdfdom_headers]
  gentoo: [dev-libs/urdfdom_headers]
  nixos: [urdfdom-headers]
  openembedded: [urdfdom-headers@meta-ros1]
  opensuse: [urdfdom-headers-devel]
  rhel: [urdfdom-headers-devel]
  slackware: [urdfdom_headers]
  ubuntu: [liburdfdom-headers-dev]
liburdfdom-tools:
  debian: [liburdfdom-tools]
  fedora: [urdfdom]
  freebsd: [ros-urdfdom]
  gentoo: [dev-libs/urdfdom]
  nixos: [urdfdom]
  openembedded: [urdfdom@meta-ros1]
  rhel: [urdfdom]
  slackware: [urdfdom]
  ubuntu: [liburdfdom-tools]
libusb:
  arch: [libusb-compat]
  debian: [libusb-0.1-4]
  fedora: [libusb-compat-0.1]
  gentoo: ['virtual/libusb:0']
  macports: [libusb]
  nixos: [libusb-compat-0_1]
  rhel: [libusb]
  ubuntu: [libusb-0.1-4]
libusb-1.0:
  arch: [libusb]
  debian: [libusb-1.0-0]
  fedora: [libusbx]
  gentoo: ['virtual/libusb:1']
  nixos: [libusb1]
  openembedded: [libusb1@openembedded-core]
  opensuse: [libusb-1_0-0]
  rhel: [libusbx]
  ubuntu: [libusb-1.0-0]
libusb-1.0-dev:
  arch: [libusb]
  debian: [libusb-1.0-0-dev]
  fedora: [libusbx-devel]
  gentoo: ['virtual/libusb:1']
  macports: [libusb]
  nixos: [libusb1]
  openembedded: [libusb1@openembedded-core]
  opensuse: [libusb-1_0-devel]
  rhel: [libusbx-devel]
  ubuntu: [libusb-1.0-0-dev]
libusb-dev:
  arch: [libusb-compat]
  debian: [libusb-dev]
  fedora: [libusb-compat-0.1-devel]
  gentoo: [virtual/libusb]
  macports: [libusb]
  nixos: [libusb1]
  openembedded: [libusb1@openembedded-core]
  opensuse: [libusb-1_0-devel]
  rhel: [libusb-devel]
  ubuntu: [libusb-dev]
libuv-dev:
  debian:
  ubuntu:
    bionic: [libuv0.10-dev]
libuv1-dev:
  arch: [libuv]
  debian:
    '*': [libuv1-dev]
  fedora: [libuv-devel]
  gentoo: [dev-libs/libuv]
  nixos: [libuv]
  ubuntu: [libuv1-dev]
libuvc-dev:
  debian:
    '*': [libuvc-dev]
    stretch: null
  gentoo: [media-libs/libuvc]
  nixos: [libuvc]
  ubuntu:
    '*': [libuvc-dev]
libv4l-dev:
  arch: [v4l-utils]
  debian: [libv4l-dev]
  fedora: [libv4l-devel]
  freebsd: [libv4l]
  gentoo: [media-libs/libv4l]
  nixos: [libv4l]
  openembedded: [v4l-utils@meta-oe]
  opensuse: [libv4l-devel]
  rhel: [libv4l-devel]
  slackware:
    slackpkg:
      packages: [v4l-utils]
  ubuntu: [libv4l-dev]
libvlc:
  arch: [vlc]
  debian:
    '*': [libvlc5, vlc-bin]
  fedora: [vlc-core]
  gentoo: [media-video/vlc]
  nixos: [vlc]
  openembedded: [vlc@meta-multimedia]
  opensuse: [libvlc5, vlc-noX]
  ubuntu:
    '*': [libvlc5, vlc-bin]
libvlc-dev:
  arch: [vlc]
  debian: [libvlc-dev]
  fedora: [vlc-devel]
  gentoo: [media-video/vlc]
  nixos: [vlc]
  openembedded: [vlc@meta-multimedia]
  opensuse: [vlc-devel]
  ubuntu: [libvlc-dev]
libvlccore-dev:
  debian: [libvlccore-dev]
  fedora: [vlc-devel]
  opensuse: [vlc-devel]
  ubuntu: [libvlccore-dev]
libvorbis-dev:
  alpine: [libvorbis-dev]
  arch: [libvorbis]
  debian: [libvorbis-dev]
  fedora: [libvorbis-devel]
  openembedded: [libvorbis@openembedded-core]
  opensuse: [libvorbis-devel]
  rhel: [libvorbis-devel]
  ubuntu: [libvorbis-dev]
libvpx-dev:
  arch: [libvpx]
  debian: [libvpx-dev]
  fedora: [libvpx-devel]
  gentoo: [media-libs/libvpx]
  nixos: [libvpx]
  rhel: [libvpx-devel]
  ubuntu: [libvpx-dev]
libvtk:
  arch: [vtk]
  debian:
    buster: [libvtk7-dev]
    stretch: [libvtk6-dev]
    wheezy: [libvtk5-dev]
  fedora: [vtk-devel]
  freebsd: [vtk6]
  gentoo: ['sci-libs/vtk[boost,python,qt5]']
  macports: [vtk-devel]
  nixos: [vtk]
  opensuse: [vtk-devel]
  ubuntu:
    '*': [libvtk7-dev]
    bionic: [libvtk6-dev]
libvtk-java:
  arch: [vtk]
  debian:
    buster: [libvtk7-java]
    stretch: [libvtk6-java]
    wheezy: [libvtk-java]
  fedora: [vtk-java]
  freebsd: [vtk6]
  gentoo: ['sci-libs/vtk[java]']
  opensuse: [vtk-java]
  slackware: [VTK]
  ubuntu:
    '*': [libvtk7-java]
    bionic: [libvtk6-java]
libvtk-qt:
  arch: [vtk]
  debian:
    buster: [libvtk7-qt-dev]
    stretch: [libvtk6-qt-dev]
    wheezy: [libvtk5-qt4-dev]
  fedora: [vtk-qt]
  freebsd: [vtk6]
  gentoo: ['sci-libs/vtk[qt5,rendering]']
  nixos: [vtkWithQt5]
  opensuse: [vtk-qt]
  slackware: [VTK]
  ubuntu:
    '*': [libvtk7-qt-dev]
    bionic: [libvtk6-qt-dev]
libvtk9-dev:
  debian: [libvtk9-dev]
  ubuntu:
    '*': [libvtk9-dev]
    bionic: null
    focal: null
libvulkan-dev:
  arch: [vulkan-icd-loader, vulkan-headers]
  debian: [libvulkan-dev]
  fedora: [vulkan-devel]
  gentoo: [media-libs/vulkan-loader]
  nixos: [vulkan-loader]
  openembedded: [vulkan-headers@openembedded-core]
  rhel:
    '*': [vulkan-loader-devel, vulkan-headers]
    '7': [vulkan-devel]
  ubuntu:
    '*': [libvulkan-dev]
libwebp-dev:
  arch: [libwebp]
  debian: [libwebp-dev]
  fedora: [libwebp-devel]
  freebsd: [webp]
  gentoo: [media-libs/libwebp]
  nixos: [libwebp]
  openembedded: [libwebp@openembedded-core]
  ubuntu: [libwebp-dev]
libwebp-tools:
  alpine: [libwebp-tools]
  debian: [webp]
  fedora: [libwebp-tools]
  opensuse: [libwebp-tools]
  osx:
    homebrew:
      packages: [webp]
  rhel:
    '*': [libwebp-tools]
    '8': null
  ubuntu: [webp]
libwebsocketpp-dev:
  arch: [websocketpp]
  debian: [libwebsocketpp-dev]
  fedora: [websocketpp-devel]
  gentoo: [dev-cpp/websocketpp]
  nixos: [websocketpp]
  openembedded: [websocketpp@meta-oe]
  rhel: [websocketpp-devel]
  ubuntu: [libwebsocketpp-dev]
libwebsockets-dev:
  alpine: [libwebsockets-dev]
  arch: [libwebsockets]
  debian: [libwebsockets-dev]
  fedora: [libwebsockets-devel]
  gentoo: [net-libs/libwebsockets]
  nixos: [libwebsockets]
  opensuse: [libwebsockets-devel]
  rhel: [libwebsockets-devel]
  ubuntu: [libwebsockets-dev]
libx11:
  alpine: [libx11]
  arch: [libx11]
  debian: [libx11-dev]
  fedora: [libX11]
  gentoo: [x11-libs/libX11]
  macports: [xorg-libX11]
  nixos: [libx11]
  openembedded: [libx11@openembedded-core]
  opensuse: [libX11-6]
  rhel: [libX11]
  ubuntu: [libx11-dev]
libx11-dev:
  alpine: [libx11-dev]
  arch: [libx11]
  debian: [libx11-dev]
  fedora: [libX11-devel]
  freebsd: [libX11]
  gentoo: [x11-libs/libX11]
  nixos: [libx11]
  openembedded: [libx11@openembedded-core]
  opensuse: [libX11-devel]
  rhel: [libX11-devel]
  ubuntu: [libx11-dev]
libx11-xcb-dev:
  alpine: [libx11-dev]
  arch: [libx11]
  debian: [libx11-xcb-dev]
  fedora: [libX11-devel]
  gentoo: [x11-libs/libX11]
  nixos: [libx11]
  opensuse: [libX11-devel]
  rhel: [libX11-devel]
  ubuntu: [libx11-xcb-dev]
libx264-dev:
  arch: [x264]
  debian: [libx264-dev]
  fedora: [x264-devel]
  gentoo: [media-libs/x264]
  nixos: [x264]
  openembedded: [x264@openembedded-core]
  ubuntu: [libx264-dev]
libxaw:
  alpine: [libxaw-dev]
  arch: [libxaw]
  debian: [libxaw7-dev]
  fedora: [libXaw-devel]
  freebsd: [libXaw]
  gentoo: [x11-libs/libXaw]
  macports: [xorg-libXaw]
  nixos: [libxaw]
  openembedded: [libxaw@meta-oe]
  opensuse: [xorg-x11-devel]
  rhel: [libXaw-devel]
  ubuntu: [libxaw7-dev]
libxcb-cursor0:
  alpine: [xcb-util-cursor]
  arch: [xcb-util-cursor]
  debian: [libxcb-cursor0]
  fedora: [xcb-util-cursor]
  gentoo: [xcb-util-cursor]
  nixos: [xcb-util-cursor-HEAD]
  opensuse: [libxcb-cursor0]
  osx:
    homebrew:
      packages: [xcb-util-cursor]
  rhel: [xcb-util-cursor]
  ubuntu: [libxcb-cursor0]
libxcb-randr0-dev:
  alpine: [libxcb-dev]
  arch: [libxcb]
  debian: [libxcb-randr0-dev]
  fedora: [libxcb-devel]
  gentoo: [x11-libs/libxcb]
  nixos: [libxcb]
  rhel: [libxcb-devel]
  ubuntu: [libxcb-randr0-dev]
libxcursor-dev:
  arch: [libxcursor]
  debian: [libxcursor-dev]
  fedora: [libXcursor-devel]
  nixos: [libxcursor]
  openembedded: [libxcursor@openembedded-core]
  rhel: [libXcursor-devel]
  ubuntu: [libxcursor-dev]
libxenomai-dev:
  debian:
    wheezy: [libxenomai-dev]
  ubuntu: [libxenomai-dev]
libxext:
  arch: [libxext]
  debian: [libxext-dev]
  fedora: [libXext-devel]
  freebsd: [libXext]
  gentoo: [x11-libs/libXext]
  macports: [xorg-libXext]
  nixos: [libxext]
  openembedded: [libxext@openembedded-core]
  opensuse: [xorg-x11-libXext-devel]
  rhel: [libXext-devel]
  ubuntu: [libxext-dev]
libxft-dev:
  arch: [libxft]
  debian: [libxft-dev]
  fedora: [libXft-devel]
  gentoo: [x11-libs/libXft]
  nixos: [libxft]
  openembedded: [libxft@openembedded-core]
  ubuntu: [libxft-dev]
libxi-dev:
  arch: [libxi]
  debian: [libxi-dev]
  fedora: [libXi-devel]
  gentoo: [x11-libs/libXi]
  nixos: [libxi]
  openembedded: [libxi@openembedded-core]
  rhel: [libXi-devel]
  ubuntu: [libxi-dev]
libxinerama-dev:
  arch: [libxinerama]
  debian: [libxinerama-dev]
  fedora: [libXinerama-devel]
  gentoo: [x11-libs/libXinerama]
  nixos: [libxinerama]
  openembedded: [libxinerama@openembedded-core]
  rhel: [libXinerama-devel]
  ubuntu: [libxinerama-dev]
libxkbcommon-dev:
  arch: [libxkbcommon]
  debian: [libxkbcommon-dev]
  fedora: [libxkbcommon-devel]
  nixos: [libxkbcommon]
  openembedded: [libxkbcommon@openembedded-core]
  rhel: [libxkbcommon-devel]
  ubuntu: [libxkbcommon-dev]
libxml++-2.6:
  arch: [libxml++]
  debian: [libxml++2.6-dev]
  fedora: [libxml++, libxml++-devel]
  gentoo: ['dev-cpp/libxmlpp:2.6']
  nixos: [libxmlxx]
  ubuntu: [libxml++2.6-dev]
libxml2:
  arch: [libxml2]
  debian: [libxml2-dev]
  fedora: [libxml2-devel]
  freebsd: [libxml2]
  gentoo: [dev-libs/libxml2]
  macports: [libxml2]
  nixos: [libxml2]
  openembedded: [libxml2@openembedded-core]
  opensuse: [libxml2-devel]
  rhel: [libxml2-devel]
  ubuntu: [libxml2-dev]
libxml2-utils:
  alpine: [libxml2-utils]
  arch: [libxml2]
  debian: [libxml2-utils]
  fedora: [libxml2]
  freebsd: [libxml2]
  gentoo: [dev-libs/libxml2]
  nixos: [libxml2]
  openembedded: [libxml2@openembedded-core]
  rhel: [libxml2]
  ubuntu: [libxml2-utils]
libxmlrpc-c++:
  arch: [libxmlrpc]
  debian: [libxmlrpc-c++8-dev]
  fedora: [xmlrpc-c-devel]
  gentoo: [dev-libs/xmlrpc-c]
  nixos: [xmlrpc_c]
  openembedded: [xmlrpc-c@meta-oe]
  rhel: [xmlrpc-c-devel]
  ubuntu: [libxmlrpc-c++8-dev]
libxmu-dev:
  arch: [libxmu]
  debian: [libxmu-dev]
  fedora: [libXmu-devel]
  gentoo: [x11-libs/libXmu]
  nixos: [libxmu]
  openembedded: [libxmu@openembedded-core]
  rhel: [libXmu-devel]
  ubuntu: [libxmu-dev]
libxrandr:
  alpine: [libxrandr-dev]
  arch: [libxrandr]
  debian: [libxrandr-dev]
  fedora: [libXrandr-devel]
  freebsd: [libXrandr]
  gentoo: [x11-libs/libXrandr]
  macports: [xorg-libXrandr]
  nixos: [libxrandr]
  openembedded: [libxrandr@openembedded-core]
  rhel: [libXrandr-devel]
  ubuntu: [libxrandr-dev]
libxslt:
  arch: [libxslt]
  debian: [libxslt1-dev]
  fedora: [libxslt-devel]
  gentoo: [dev-libs/libxslt]
  macports: [libxslt]
  nixos: [libxslt]
  ubuntu: [libxslt1-dev]
libxss1:
  arch: [libxss]
  debian: [libxss1]
  fedora: [libXScrnSaver]
  gentoo: [x11-libs/libXScrnSaver]
  nixos: [libxscrnsaver]
  ubuntu: [libxss1]
libxt-dev:
  arch: [libxt]
  debian: [libxt-dev]
  fedora: [libXt-devel]
  gentoo: [x11-libs/libXt]
  nixos: [libxtst]
  openembedded: [libxt@openembedded-core]
  ubuntu: [libxt-dev]
libxtst-dev:
  arch: [libxtst]
  debian: [libxtst-dev]
  fedora: [libXtst-devel]
  gentoo: [x11-libs/libXtst]
  openembedded: [libxtst@openembedded-core]
  ubuntu: [libxtst-dev]
libxxf86vm:
  arch: [libxxf86vm]
  debian: [libxxf86vm-dev]
  fedora: [libXxf86vm-devel]
  freebsd: [libXxf86vm]
  gentoo: [x11-libs/libXxf86vm]
  macports: [xorg-libXxf86vm]
  nixos: [libxxf86vm]
  openembedded: [libxxf86vm@openembedded-core]
  opensuse: [xorg-x11-devel]
  rhel: [libXxf86vm-devel]
  ubuntu: [libxxf86vm-dev]
libxxhash-dev:
  alpine: [xxhash-dev]
  arch: [xxhash]
  debian: [libxxhash-dev]
  fedora: [xxhash-devel]
  freebsd: [xxhash]
  gentoo: [dev-libs/xxhash]
  nixos: [xxHash]
  opensuse: [xxhash]
  osx:
    macports: [xxhash]
  rhel:
    '*': [xxhash-devel]
    '8': null
    '9': null
  ubuntu: [libxxhash-dev]
libyaml:
  alpine: [yaml]
  arch: [libyaml]
  debian: [libyaml-0-2]
  fedora: [libyaml]
  freebsd: [libyaml]
  gentoo: [dev-libs/libyaml]
  nixos: [libyaml]
  openembedded: [libyaml@openembedded-core]
  opensuse: [libyaml-devel]
  rhel: [libyaml]
  ubuntu: [libyaml-0-2]
libyaml-dev:
  alpine: [yaml-dev]
  arch: [libyaml]
  debian: [libyaml-dev]
  fedora: [libyaml-devel]
  freebsd: [libyaml]
  gentoo: [dev-libs/libyaml]
  nixos: [libyaml]
  openembedded: [libyaml@openembedded-core]
  opensuse: [libyaml-devel]
  rhel: [libyaml-devel]
  ubuntu: [libyaml-dev]
libyuv-dev:
  alpine: [libyuv]
  arch: [libyuv]
  debian: [libyuv-dev]
  fedora: [libyuv-devel]
  freebsd: [libyuv]
  gentoo: [media-libs/libyuv]
  nixos: [libyuv]
  rhel: [libyuv-devel]
  ubuntu:
    '*': [libyuv-dev]
    focal: null
libzip-dev:
  arch: [libzip]
  debian: [libzip-dev]
  fedora: [libzip-devel]
  gentoo: [dev-libs/libzip]
  nixos: [libzip]
  openembedded: [libzip@meta-oe]
  rhel: [libzip-devel]
  ubuntu: [libzip-dev]
libzmq3-dev:
  arch: [zeromq]
  debian:
    '*': [libzmq3-dev, cppzmq-dev]
    bullseye: [libzmq3-dev]
    buster: [libzmq3-dev]
  fedora: [cppzmq-devel]
  gentoo: [net-libs/cppzmq]
  nixos: [cppzmq]
  openembedded: [zeromq@meta-oe]
  opensuse: [zeromq-devel]
  rhel: [cppzmq-devel]
  ubuntu:
    '*': [libzmq3-dev, cppzmq-dev]
    bionic: [libzmq3-dev]
    focal: [libzmq3-dev]
    jammy: [libzmq3-dev]
libzmqpp-dev:
  ubuntu: [libzmqpp-dev]
libzmqpp3:
  gentoo: [net-libs/cppzmq]
  ubuntu: [libzmqpp3]
libzstd-dev:
  alpine: [zstd-dev]
  arch: [zstd]
  debian: [libzstd-dev]
  fedora: [libzstd-devel]
  freebsd: [zstd]
  gentoo: [app-arch/zstd]
  nixos: [zstd]
  openembedded: [zstd@openembedded-core]
  rhel: [libzstd-devel]
  ubuntu:
    '*': [libzstd-dev]
libzxing-dev:
  alpine: [zxing-cpp-dev]
  arch: [zxing-cpp]
  debian: [libzxing-dev]
  fedora: [zxing-cpp-devel]
  gentoo: [media-libs/zxing-cpp]
  nixos: [zxing-cpp]
  osx:
    homebrew:
      packages: [zxing-cpp]
  rhel: [zxing-cpp-devel]
  ubuntu:
    '*': [libzxing-dev]
    focal: [libzxingcore-dev]
    jammy: [libzxingcore-dev]
light-locker:
  arch: [light-locker]
  debian: [light-locker]
  fedora: [light-locker]
  ubuntu: [light-locker]
lighttpd:
  arch: [lighttpd]
  debian: [lighttpd]
  fedora: [lighttpd]
  nixos: [lighttpd]
  openembedded: [lighttpd@openembedded-core]
  ubuntu: [lighttpd]
lilypond:
  arch: [lilypond]
  debian: [lilypond]
  fedora: [lilypond]
  opensuse: [lilypond]
  ubuntu: [lilypond]
linphone:
  debian: [linphone]
  fedora: [linphone]
  gentoo: [net-voip/linphone]
  nixos: [linphone]
  ubuntu: [linphone]
linux-headers-generic:
  arch: [linux-headers]
  debian:
    stretch: [linux-headers-4.9.0-11-all]
    wheezy: [linux-headers-3.2.0-4-all]
  fedora: [kernel-headers, kernel-devel]
  gentoo: [sys-kernel/linux-headers]
  nixos: [linuxHeaders]
  openembedded: [linux-libc-headers@openembedded-core]
  rhel: [kernel-headers, kernel-devel]
  ubuntu: [linux-headers-generic]
linux-kernel-headers:
  arch: [linux-api-headers]
  debian: [linux-libc-dev]
  fedora: [kernel-headers]
  gentoo: [sys-kernel/linux-headers]
  nixos: [linuxHeaders]
  openembedded: [linux-libc-headers@openembedded-core]
  rhel: [kernel-headers]
  ubuntu: [linux-libc-dev]
llvm:
  arch: [llvm]
  debian: [llvm]
  fedora: [llvm]
  gentoo: [sys-devel/llvm]
  nixos: [llvm]
  openembedded: [llvm@openembedded-core]
  ubuntu: [llvm]
llvm-7:
  debian:
    buster: [llvm-7]
    stretch: [llvm-7]
  nixos: [llvm_7]
  openembedded: [llvm@openembedded-core]
  ubuntu:
    bionic: [llvm-7]
    focal: [llvm-7]
llvm-7-dev:
  debian:
    buster: [llvm-7-dev]
    stretch: [llvm-7-dev]
  nixos: [llvm_7]
  openembedded: [llvm@openembedded-core]
  ubuntu:
    bionic: [llvm-7-dev]
    focal: [llvm-7-dev]
llvm-dev:
  arch: [llvm]
  debian: [llvm-dev]
  fedora: [llvm-devel]
  gentoo: [sys-devel/llvm]
  nixos: [llvm]
  openembedded: [llvm@openembedded-core]
  ubuntu: [llvm-dev]
lm-sensors:
  arch: [lm_sensors]
  debian: [lm-sensors]
  fedora: [lm_sensors]
  gentoo: [sys-apps/lm_sensors]
  nixos: [lm_sensors]
  openembedded: [lmsensors@meta-oe]
  rhel: [lm_sensors]
  ubuntu: [lm-sensors]
log4cplus:
  arch: [log4cplus]
  debian: [liblog4cplus-dev]
  fedora: [log4cplus-devel]
  nixos: [log4cplus]
  openembedded: [log4cplus@openembedded-core]
  rhel: [log4cplus-devel]
  ubuntu: [liblog4cplus-dev]
log4cxx:
  alpine: [log4cxx-dev]
  arch: [log4cxx]
  cygwin: [liblog4cxx-devel]
  debian:
    bullseye: [liblog4cxx-dev]
    buster: [liblog4cxx-dev]
    squeeze: [liblog4cxx10-dev]
    stretch: [liblog4cxx-dev]
    wheezy: [liblog4cxx10-dev]
  fedora: [log4cxx-devel]
  freebsd: [log4cxx]
  gentoo: [dev-libs/log4cxx]
  macports: [ros-log4cxx]
  nixos: [log4cxx]
  openembedded: [log4cxx@meta-ros-common]
  opensuse: [liblog4cxx-devel]
  rhel: [log4cxx-devel]
  slackware: [apache-log4cxx]
  ubuntu:
    '*': [liblog4cxx-dev]
lsb-release:
  alpine: [lsb-release-minimal]
  arch: [lsb-release]
  debian: [lsb-release]
  fedora: [lsb_release]
  gentoo: [sys-apps/lsb-release]
  nixos: [lsb-release]
  openembedded: [lsb-release@openembedded-core]
  opensuse: [lsb-release]
  rhel:
    '*': [lsb-release]
    '8': [redhat-lsb-core]
  slackware: [lsb-release]
  ubuntu: [lsb-release]
lttng-modules:
  debian: [lttng-modules-dkms]
  gentoo: [dev-util/lttng-modules]
  openembedded: [lttng-modules@openembedded-core]
  ubuntu: [lttng-modules-dkms]
lttng-tools:
  debian: [lttng-tools]
  fedora: [lttng-tools]
  gentoo: [dev-util/lttng-tools]
  nixos: [lttng-tools]
  openembedded: [lttng-tools@openembedded-core]
  rhel: [lttng-tools]
  ubuntu: [lttng-tools]
lua-dev:
  arch: [lua]
  debian: [liblua5.1-0-dev]
  fedora: [compat-lua-devel]
  gentoo: [dev-lang/lua]
  macports: [lua51]
  nixos: [lua]
  openembedded: [lua@openembedded-core]
  rhel: [compat-lua-devel]
  ubuntu: [liblua5.1-0-dev]
lua5.2-dev:
  arch: [lua52]
  debian: [liblua5.2-dev]
  fedora: [lua-devel]
  gentoo: ['dev-lang/lua:5.2']
  nixos: [lua5]
  openembedded: [lua@meta-oe]
  rhel: [lua-devel]
  ubuntu: [liblua5.2-dev]
lz4:
  alpine: [lz4-dev]
  arch: [lz4]
  debian: [liblz4-dev, lz4]
  fedora: [lz4-devel, lz4]
  freebsd: [liblz4]
  gentoo: [app-arch/lz4]
  nixos: [lz4]
  openembedded: [lz4@openembedded-core]
  opensuse: [liblz4-devel, lz4]
  rhel: [lz4-devel, lz4]
  slackware: [lz4]
  ubuntu: [liblz4-dev, lz4]
m2r:
  alpine:
    pip:
      packages: [m2r]
  arch:
    pip:
      packages: [m2r]
  debian:
    '*': [m2r]
    buster:
      pip:
        packages: [m2r]
  fedora: [python3-m2r]
  gentoo:
    pip:
      packages: [m2r]
  nixos: [m2r]
  opensuse: [python3-m2r]
  osx:
    pip:
      packages: [m2r]
  ubuntu:
    '*': [m2r]
    bionic: null
m4:
  arch: [m4]
  debian: [m4]
  fedora: [m4]
  gentoo: [sys-devel/m4]
  nixos: [m4]
  opensuse: [m4]
  ubuntu: [m4]
mapnik-utils:
  arch: [mapnik]
  debian: [mapnik-utils]
  fedora: [mapnik-utils]
  ubuntu: [mapnik-utils]
matio:
  debian: [libmatio-dev]
  fedora: [matio-devel]
  gentoo: [sci-libs/matio]
  nixos: [matio]
  rhel: [matio-devel]
  ubuntu: [libmatio-dev]
maven:
  alpine: [maven]
  arch: [maven]
  debian: [maven]
  fedora: [maven]
  gentoo: [dev-java/maven-bin]
  nixos: [maven]
  rhel: [maven]
  ubuntu: [maven]
mayavi:
  debian: [mayavi2]
  fedora: [Mayavi]
  gentoo: [sci-visualization/mayavi]
  ubuntu: [mayavi2]
meld:
  arch: [meld]
  debian: [meld]
  fedora: [meld]
  gentoo: [dev-util/meld]
  nixos: [meld]
  ubuntu: [meld]
mercurial:
  arch: [mercurial]
  debian: [mercurial]
  fedora: [mercurial]
  freebsd: [mercurial]
  gentoo: [dev-vcs/mercurial]
  macports: [mercurial]
  nixos: [mercurial]
  openembedded: [mercurial@meta-oe]
  opensuse: [mercurial]
  ubuntu: [mercurial]
mesa-common-dev:
  arch: [mesa]
  debian: [mesa-common-dev]
  fedora: [mesa-libGL-devel, libdrm-devel, libX11-devel]
  gentoo: [media-libs/mesa]
  ubuntu: [mesa-common-dev]
mesa-utils:
  arch: [mesa-utils]
  debian: [mesa-utils]
  fedora: [glx-utils]
  gentoo: [x11-apps/mesa-progs]
  ubuntu: [mesa-utils]
meshlab:
  debian: [meshlab]
  fedora: [meshlab]
  gentoo: [media-gfx/meshlab]
  nixos: [meshlab]
  ubuntu: [meshlab]
mkdocs:
  debian:
    buster: [mkdocs]
    stretch: [mkdocs]
    wheezy:
      pip:
        packages: [mkdocs]
  fedora: [mkdocs]
  gentoo: [dev-python/mkdocs]
  nixos: [mkdocs]
  ubuntu:
    bionic: [mkdocs]
mkdocs-bootstrap:
  debian:
    buster: [mkdocs-bootstrap]
    stretch: [mkdocs-bootstrap]
  fedora: [mkdocs-bootstrap]
  gentoo: [dev-python/mkdocs-bootstrap]
  ubuntu:
    bionic: [mkdocs-bootstrap]
mkdocs-bootswatch:
  debian:
    buster: [mkdocs-bootswatch]
    stretch: [mkdocs-bootswatch]
  fedora: [mkdocs-bootswatch]
  gentoo: [dev-python/mkdocs-bootswatch]
  ubuntu:
    bionic: [mkdocs-bootswatch]
modemmanager:
  debian: [modemmanager]
  fedora: [ModemManager]
  opensuse: [ModemManager]
  rhel: [ModemManager]
  ubuntu: [modemmanager]
mongodb:
  gentoo: [dev-db/mongodb]
  nixos: [mongodb]
  openembedded: [mongodb@meta-oe]
  ubuntu:
    bionic: [mongodb]
    focal: [mongodb]
mongodb-dev:
  debian: [libmongoclient-dev]
  gentoo: [dev-db/mongodb]
  macports: [mongodb]
  nixos: [mongodb]
  openembedded: [mongodb@meta-oe]
  ubuntu: [libmongoclient-dev]
mono-complete:
  debian: [mono-complete]
  fedora: [mono-complete]
  gentoo: [dev-lang/mono]
  ubuntu: [mono-complete]
mono-devel:
  arch: [mono]
  debian: [mono-devel]
  fedora: [mono-devel]
  gentoo: [dev-lang/mono]
  ubuntu: [mono-devel]
mosquitto:
  arch: [mosquitto]
  debian: [mosquitto]
  fedora: [mosquitto]
  nixos: [mosquitto]
  ubuntu: [mosquitto]
mosquitto-clients:
  arch: [mosquitto]
  debian: [mosquitto-clients]
  fedora: [mosquitto]
  ubuntu: [mosquitto-clients]
mosquitto-dev:
  arch: [mosquitto]
  debian: [libmosquitto-dev]
  fedora: [mosquitto-devel]
  ubuntu: [libmosquitto-dev]
mosquittopp-dev:
  arch: [mosquitto]
  debian: [libmosquittopp-dev]
  fedora: [mosquitto-devel]
  nixos: [mosquitto]
  ubuntu: [libmosquittopp-dev]
mpfr:
  arch: [mpfr]
  debian: [libmpfr-dev]
  fedora: [mpfr]
  gentoo: [dev-libs/mpfr]
  nixos: [mpfr]
  openembedded: [mpfr@openembedded-core]
  ubuntu: [libmpfr-dev]
mpg123:
  arch: [mpg123]
  debian: [mpg123]
  fedora: [mpg123-devel]
  gentoo: [media-sound/mpg123]
  nixos: [mpg123]
  openembedded: [mpg123@openembedded-core]
  ubuntu: [mpg123]
mplayer:
  arch: [mplayer]
  debian: [mplayer]
  fedora: [mplayer]
  gentoo: [media-video/mplayer]
  nixos: [mplayer]
  ubuntu: [mplayer]
mrpt:
  debian: [libmrpt-dev]
  fedora: [mrpt-devel]
  gentoo: [sci-electronics/mrpt]
  ubuntu: [libmrpt-dev]
msgpack:
  arch: [msgpack-c]
  debian: [libmsgpack-dev]
  fedora: [msgpack-devel]
  gentoo: [dev-libs/msgpack]
  nixos: [msgpack]
  openembedded: [msgpack-c@meta-oe]
  ubuntu: [libmsgpack-dev]
msr-tools:
  arch: [msr-tools]
  debian: [msr-tools]
  fedora: [msr-tools]
  gentoo: [sys-apps/msr-tools]
  nixos: [msr-tools]
  opensuse: [msr-tools]
  rhel: [msr-tools]
  ubuntu: [msr-tools]
multistrap:
  debian: [multistrap]
  ubuntu: [multistrap]
muparser:
  arch: [muparser]
  debian: [libmuparser-dev]
  fedora: [muParser-devel]
  gentoo: [dev-cpp/muParser]
  nixos: [muparser]
  openembedded: [muparser@meta-qt5-extra]
  opensuse: [muparser-devel]
  ubuntu: [libmuparser-dev]
nanobind-dev:
  arch: [nanobind]
  debian:
    '*': [nanobind-dev]
    bookworm:
      pip:
        packages: [nanobind]
  freebsd: [nanobind]
  nixos: [python3Packages.nanobind]
  ubuntu:
    '*': [nanobind-dev]
    focal:
      pip:
        packages: [nanobind]
    jammy:
      pip:
        packages: [nanobind]
nanoflann:
  debian:
    '*': [libnanoflann-dev]
    buster: null
  nixos: [nanoflann]
  ubuntu:
    '*': [libnanoflann-dev]
    bionic: null
    focal: null
nasm:
  arch: [nasm]
  debian: [nasm]
  fedora: [nasm]
  freebsd: [nasm]
  gentoo: [dev-lang/nasm]
  macports: [nasm]
  nixos: [nasm]
  openembedded: [nasm@openembedded-core]
  opensuse: [nasm]
  rhel: [nasm]
  ubuntu: [nasm]
nbtscan:
  arch: [nbtscan]
  debian: [nbtscan]
  fedora: [nbtscan]
  gentoo: [net-analyzer/nbtscan]
  nixos: [nbtscan]
  ubuntu: [nbtscan]
net-tools:
  arch: [net-tools]
  debian: [net-tools]
  fedora: [net-tools]
  gentoo: [sys-apps/net-tools]
  nixos: [nettools]
  openembedded: [net-tools@openembedded-core]
  ubuntu: [net-tools]
netcdf:
  arch: [netcdf]
  debian: [libnetcdf-dev]
  fedora: [netcdf]
  gentoo: [sci-libs/netcdf, sci-libs/netcdf-cxx, sci-libs/netcdf-fortran]
  macports: [netcdf, netcdf-cxx]
  nixos: [netcdf]
  ubuntu: [libnetcdf-dev]
netpbm:
  arch: [netpbm]
  debian: [libnetpbm10-dev]
  fedora: [netpbm-devel]
  gentoo: [media-libs/netpbm]
  macports: [netpbm]
  nixos: [netpbm]
  opensuse: [libnetpbm-devel]
  rhel: [netpbm-devel]
  ubuntu: [libnetpbm10-dev]
network-manager:
  arch: [networkmanager]
  debian: [network-manager]
  fedora: [NetworkManager]
  gentoo: [net-misc/networkmanager]
  nixos: [networkmanager]
  opensuse: [NetworkManager]
  rhel: [NetworkManager]
  ubuntu: [network-manager]
ninja-build:
  arch: [ninja]
  debian: [ninja-build]
  fedora: [ninja-build]
  gentoo: [dev-build/ninja]
  nixos: [ninja]
  ubuntu: [ninja-build]
nite-dev:
  arch: [primesense-nite]
  debian: [nite-dev]
  fedora: [openni-nite-devel]
  ubuntu: [nite-dev]
nkf:
  debian: [nkf]
  fedora: [nkf]
  gentoo: [app-i18n/nkf]
  nixos: [nkf]
  rhel: [nkf]
  ubuntu: [nkf]
nlohmann-json-dev:
  arch: [nlohmann-json]
  debian:
    '*': [nlohmann-json3-dev]
    stretch: [nlohmann-json-dev]
  fedora: [json-devel]
  gentoo: [dev-cpp/nlohmann_json]
  nixos: [nlohmann_json]
  openembedded: [nlohmann-json@meta-oe]
  rhel: [json-devel]
  ubuntu:
    '*': [nlohmann-json3-dev]
    bionic: [nlohmann-json-dev]
nmap:
  arch: [nmap]
  debian: [nmap]
  fedora: [nmap]
  gentoo: [net-analyzer/nmap]
  nixos: [nmap]
  ubuntu: [nmap]
nodejs:
  arch: [nodejs]
  debian: [nodejs]
  fedora: [nodejs]
  gentoo: [net-libs/nodejs]
  nixos: [nodejs]
  openembedded: [nodejs@meta-oe]
  ubuntu: [nodejs]
nodejs-legacy:
  arch: [nodejs]
  debian: [nodejs-legacy]
  fedora: [nodejs]
  nixos: [nodejs]
  ubuntu: [nodejs-legacy]
npm:
  arch: [npm]
  debian: [npm]
  fedora: [npm]
  gentoo: ['net-libs/nodejs[npm]']
  nixos: [nodePackages.npm]
  ubuntu: [npm]
ntp:
  arch: [ntp]
  debian: [ntp]
  gentoo: [net-misc/ntp]
  nixos: [ntp]
  ubuntu: [ntp]
ntpdate:
  arch: [ntp]
  debian: [ntpdate]
  gentoo: [net-misc/ntp]
  nixos: [ntp]
  ubuntu: [ntpdate]
nvidia-cg:
  arch: [nvidia-cg-toolkit]
  debian: [nvidia-cg-toolkit]
  fedora: [Cg]
  gentoo: [media-gfx/nvidia-cg-toolkit]
  nixos: [nvidia_cg_toolkit]
  ubuntu: [nvidia-cg-toolkit]
nvidia-cuda:
  arch: [cuda]
  debian: [nvidia-cuda-toolkit]
  gentoo: [dev-util/nvidia-cuda-toolkit]
  nixos: [cudaPackages.cudatoolkit]
  ubuntu: [nvidia-cuda-toolkit]
nvidia-cuda-dev:
  arch: [cuda]
  debian: [nvidia-cuda-dev]
  gentoo: [dev-util/nvidia-cuda-sdk, dev-util/nvidia-cuda-gdk]
  nixos: [cudaPackages.cudatoolkit]
  ubuntu: [nvidia-cuda-dev]
nvidia-cudnn:
  arch: [cudnn]
  debian: [nvidia-cudnn]
  nixos: [cudaPackages.cudnn]
  ubuntu:
    '*': [nvidia-cudnn]
    focal: null
ocl-icd-opencl-dev:
  arch: [ocl-icd]
  debian: [ocl-icd-opencl-dev]
  fedora: [ocl-icd-devel]
  gentoo: [virtual/opencl]
  nixos: [ocl-icd]
  openembedded: [opencl-icd-loader@meta-oe]
  rhel: [ocl-icd-devel]
  ubuntu: [ocl-icd-opencl-dev]
octave:
  alpine: [octave]
  arch: [octave]
  debian: [octave]
  fedora: [octave]
  gentoo: [sci-mathematics/octave]
  openembedded: [octave@meta-oe]
  opensuse: [octave]
  rhel: [octave]
  ubuntu: [octave]
odb:
  debian: [odb]
  nixos: [libodb]
  ubuntu:
    '*': [odb]
omniidl:
  debian: [omniidl, omniorb-idl]
  fedora: [omniORB-devel]
  nixos: [omniorb]
  ubuntu: [omniidl, omniorb-idl]
omniorb:
  debian: [omniorb, omniidl, omniorb-idl, omniorb-nameserver, libomniorb4-dev]
  fedora: [omniORB, omniORB-devel, omniORB-servers]
  gentoo: [net-misc/omniORB]
  macports: [omniORB]
  nixos: [omniorb]
  ubuntu: [omniorb, omniidl, omniorb-idl, omniorb-nameserver, libomniorb4-dev]
opencascade:
  arch: [opencascade]
  debian:
    buster: [libocct-data-exchange-dev, libocct-draw-dev]
    stretch: [liboce-visualization-dev]
  fedora: [opencascade-devel]
  gentoo: [sci-libs/opencascade]
  nixos: [opencascade-occt]
  ubuntu:
    bionic: [liboce-visualization-dev]
    focal: [libocct-data-exchange-dev, libocct-draw-dev]
opencl-headers:
  arch: [opencl-headers]
  debian: [opencl-headers]
  fedora: [opencl-headers]
  gentoo: [dev-util/opencl-headers]
  nixos: [opencl-clhpp]
  openembedded: [opencl-headers@meta-oe]
  rhel: [opencl-headers]
  ubuntu: [opencl-headers]
opende:
  arch: [ode]
  debian: [libode-dev]
  fedora: [ode-devel]
  gentoo: [dev-games/ode]
  nixos: [ode]
  openembedded: [ode@meta-ros-common]
  rhel: [ode-devel]
  ubuntu: [libode-dev]
opengl:
  alpine: [mesa-dev]
  arch: [mesa]
  debian: [libgl1-mesa-dev, libglu1-mesa-dev]
  fedora: [mesa-libGL-devel, mesa-libGLU-devel]
  freebsd: [mesa-libs]
  gentoo: [virtual/opengl]
  macports: [mesa]
  nixos: [libGL, libGLU]
  openembedded: [mesa@openembedded-core]
  opensuse: [Mesa-devel]
  rhel: [mesa-libGL-devel, mesa-libGLU-devel]
  slackware:
    slackpkg:
      packages: [mesa]
  ubuntu: [libgl1-mesa-dev, libglu1-mesa-dev]
openjdk-6-jdk:
  debian:
    wheezy: [openjdk-6-jdk]
  freebsd: [openjdk6]
  ubuntu: [openjdk-6-jdk]
openmpi:
  arch: []
  debian: []
  fedora: [openmpi]
  freebsd: []
  gentoo: [sys-cluster/openmpi]
  macports: [openmpi]
  nixos: [openmpi]
  ubuntu: []
openni-dev:
  arch: [openni]
  debian: [libopenni-dev]
  fedora: [openni-devel]
  gentoo: [dev-libs/OpenNI]
  openembedded: [openni@meta-ros2]
  rhel: [openni-devel]
  ubuntu: [libopenni-dev]
openocd:
  arch: [openocd]
  debian: [openocd]
  fedora: [openocd]
  gentoo: [dev-embedded/openocd]
  nixos: [openocd]
  ubuntu: [openocd]
opensplice:
  gentoo: [sci-libs/opensplice]
openssh-client:
  arch: [openssh]
  debian: [openssh-client]
  fedora: [openssh-clients]
  gentoo: [net-misc/openssh]
  nixos: [openssh]
  ubuntu: [openssh-client]
openssh-server:
  arch: [openssh]
  debian: [openssh-server]
  fedora: [openssh-server]
  gentoo: [net-misc/openssh]
  nixos: [openssh]
  ubuntu: [openssh-server]
openssl:
  alpine: [openssl]
  arch: [openssl]
  debian: [openssl]
  fedora: [openssl]
  freebsd: [openssl]
  gentoo: [dev-libs/openssl]
  nixos: [openssl]
  openembedded: [openssl@openembedded-core]
  opensuse: [openssl]
  rhel: [openssl]
  ubuntu: [openssl]
optipng:
  arch: [optipng]
  debian: [optipng]
  fedora: [optipng]
  gentoo: [media-gfx/optipng]
  nixos: [optipng]
  ubuntu: [optipng]
osm2pgsql:
  arch: [osm2pgsql]
  debian: [osm2pgsql]
  fedora: [osm2pgsql]
  gentoo: [sci-geosciences/osm2pgsql]
  nixos: [osm2pgsql]
  ubuntu: [osm2pgsql]
osmium:
  arch: [libosmium]
  debian: [libosmium2-dev]
  fedora: [libosmium-devel]
  nixos: [libosmium]
  ubuntu: [libosmium2-dev]
pandoc:
  arch: [pandoc-cli]
  debian: [pandoc]
  fedora: [pandoc]
  gentoo: [app-text/pandoc]
  nixos: [pandoc]
  rhel: [pandoc]
  ubuntu: [pandoc]
patchelf:
  alpine: [patchelf]
  arch: [patchelf]
  debian: [patchelf]
  fedora: [patchelf]
  freebsd: [sysutils/patchelf]
  gentoo: [dev-util/patchelf]
  macports: [patchelf]
  nixos: [patchelf]
  openembedded: [patchelf@openembedded-core]
  opensuse: [patchelf]
  osx:
    homebrew:
      packages: [patchelf]
  rhel: [patchelf]
  slackware: [patchelf]
  ubuntu: [patchelf]
pcre:
  alpine: [pcre-dev]
  arch: [pcre]
  debian: [libpcre3-dev]
  fedora: [pcre-devel]
  gentoo: [dev-libs/libpcre]
  macports: [pcre]
  nixos: [pcre]
  openembedded: [libpcre@meta-ros-common]
  rhel: [pcre-devel]
  ubuntu: [libpcre3-dev]
pcre-dev:
  arch: [pcre]
  debian: [libpcre++-dev]
  fedora: [pcre-devel]
  gentoo: [dev-libs/libpcre]
  nixos: [pcre]
  rhel: [pcre-devel]
  ubuntu: [libpcre++-dev]
pcscd:
  alpine: [pcsc-lite]
  arch: [pcsclite]
  debian: [pcscd]
  fedora: [pcsc-lite]
  gentoo: [sys-apps/pcsc-lite]
  nixos: [pcsclite]
  ubuntu: [pcscd]
phantomjs:
  debian:
    buster: [phantomjs]
    stretch: [phantomjs]
  gentoo: [www-client/phantomjs]
  nixos: [phantomjs]
  ubuntu: [phantomjs]
php:
  arch: [php]
  debian:
    buster: [php7.1]
    stretch: [php7.0]
  fedora: [php]
  gentoo: [dev-lang/php]
  nixos: [php]
  openembedded: [php@meta-oe]
pigz:
  arch: [pigz]
  debian: [pigz]
  fedora: [pigz]
  gentoo: [app-arch/pigz]
  nixos: [pigz]
  openembedded: [pigz@openembedded-core]
  ubuntu: [pigz]
pkg-config:
  alpine: [pkgconf]
  arch: [pkgconf]
  cygwin: [pkg-config]
  debian: [pkg-config]
  fedora: [pkgconfig]
  freebsd: [pkgconf]
  gentoo: [virtual/pkgconfig]
  macports: [pkgconfig]
  nixos: [pkg-config]
  openembedded: [pkgconfig@openembedded-core]
  opensuse: [pkg-config]
  rhel: [pkgconfig]
  slackware:
    slackpkg:
      packages: [pkg-config]
  ubuntu: [pkg-config]
pmccabe:
  alpine: [pmccabe]
  debian: [pmccabe]
  nixos: [pmccabe]
  opensuse:
    '*': [pmccabe]
    '15.2': null
    '15.3': null
  osx:
    homebrew:
      packages: [pmccabe]
  ubuntu: [pmccabe]
pmount:
  debian: [pmount]
  fedora: [pmount]
  gentoo: [sys-apps/pmount]
  nixos: [pmount]
  ubuntu: [pmount]
pocketsphinx-bin:
  debian:
    buster: [pocketsphinx]
    stretch: [pocketsphinx]
  fedora: [pocketsphinx]
  gentoo: [app-accessibility/pocketsphinx]
  nixos: [pocketsphinx]
polyclipping-dev:
  debian:
    buster: [libpolyclipping-dev]
    stretch: [libpolyclipping-dev]
  fedora: [polyclipping-devel]
  ubuntu: [libpolyclipping-dev]
poppler-utils:
  arch: [poppler]
  debian: [poppler-utils]
  fedora: [poppler-utils]
  gentoo: [app-text/poppler]
  ubuntu: [poppler-utils]
portaudio:
  arch: [portaudio]
  debian: [libportaudio-dev]
  fedora: [portaudio-devel]
  gentoo: [media-libs/portaudio]
  nixos: [portaudio]
  openembedded: [portaudio-v19@meta-oe]
  ubuntu: [libportaudio-dev]
portaudio19-dev:
  debian: [portaudio19-dev]
  fedora: [portaudio-devel]
  gentoo: [=media-libs/portaudio-19*]
  nixos: [portaudio]
  openembedded: [portaudio-v19@meta-oe]
  ubuntu: [portaudio19-dev]
postfix:
  alpine: [postfix]
  arch: [postfix]
  debian: [postfix]
  fedora: [postfix]
  nixos: [postfix]
  openembedded: [postfix@meta-networking]
  opensuse: [postfix]
  rhel: [postfix]
  ubuntu: [postfix]
postgresql:
  arch: [postgresql, postgresql-libs, postgresql-docs]
  debian: [postgresql, postgresql-contrib]
  fedora: [postgresql-server, postgresql-contrib]
  nixos: [postgresql]
  openembedded: [postgresql@meta-oe]
  ubuntu: [postgresql, postgresql-contrib]
postgresql-9.x-postgis:
  debian:
    buster: [postgresql-9.6-postgis-2.3, postgresql-contrib, postgresql-server-dev-all]
    stretch: [postgresql-9.6-postgis-2.3, postgresql-contrib, postgresql-server-dev-all]
    wheezy: [postgresql-9.4-postgis-2.1, postgresql-contrib, postgresql-server-dev-all]
  fedora: [postgis]
  gentoo: [dev-db/postgis, =dev-db/postgresql-9*]
postgresql-client:
  debian: [postgresql-client]
  fedora: [postgresql]
  gentoo: [dev-db/postgresql]
  nixos: [postgresql]
  ubuntu: [postgresql-client]
postgresql-postgis:
  debian:
    buster: [postgresql-11-postgis-2.5, postgresql-contrib, postgresql-server-dev-all]
    stretch: [postgresql-9.6-postgis-2.3, postgresql-contrib, postgresql-server-dev-all]
  fedora: [postgis]
  gentoo: [dev-db/postgis, =dev-db/postgresql-9*]
  nixos: [postgresqlPackages.postgis]
  ubuntu:
    bionic: [postgresql-10-postgis-2.4, postgresql-contrib, postgresql-server-dev-all]
    focal: [postgresql-12-postgis-3, postgresql-contrib, postgresql-server-dev-all]
potrace:
  arch: [potrace]
  debian: [potrace]
  fedora: [potrace]
  nixos: [potrace]
  rhel: [potrace]
  ubuntu: [potrace]
powertop:
  arch: [powertop]
  debian: [powertop]
  fedora: [powertop]
  nixos: [powertop]
  openembedded: [powertop@openembedded-core]
  ubuntu: [powertop]
procps:
  arch: [procps-ng]
  debian: [procps]
  fedora: [procps-ng]
  gentoo: [sys-process/procps]
  nixos: [procps]
  openembedded: [procps@openembedded-core]
  rhel: [procps-ng]
  ubuntu: [procps]
proj:
  arch: [proj]
  debian: [libproj-dev]
  fedora: [proj-devel]
  freebsd: [proj]
  gentoo: [sci-libs/proj]
  nixos: [proj]
  openembedded: [proj@meta-oe]
  opensuse: [proj]
  rhel: [proj-devel]
  slackware: [proj]
  ubuntu: [libproj-dev]
protobuf:
  arch: [protobuf]
  debian:
    bookworm: [libprotobuf32]
    bullseye: [libprotobuf23]
    buster: [libprotobuf17]
    trixie: [libprotobuf32t64]
  fedora: [protobuf]
  freebsd: [protobuf]
  gentoo: [dev-libs/protobuf]
  macports: [protobuf-cpp]
  nixos: [protobuf]
  openembedded: [protobuf@meta-oe]
  opensuse: [libprotobuf9]
  rhel: [protobuf]
  slackware: [protobuf]
  ubuntu:
    bionic: [libprotobuf10]
    focal: [libprotobuf17]
    jammy: [libprotobuf23]
    noble: [libprotobuf32t64]
    resolute: [libprotobuf32t64]
protobuf-compiler-grpc:
  arch: [grpc]
  debian: [protobuf-compiler-grpc]
  fedora: [grpc-plugins]
  nixos: [grpc]
  rhel:
    '8': null
    '9': [grpc-plugins]
  ubuntu: [protobuf-compiler-grpc]
protobuf-dev:
  arch: [protobuf]
  debian: [libprotobuf-dev, protobuf-compiler, libprotoc-dev]
  fedora: [protobuf-devel, protobuf-compiler]
  freebsd: [protobuf]
  gentoo: [dev-libs/protobuf]
  macports: [protobuf-cpp]
  nixos: [protobuf]
  openembedded: [protobuf@meta-oe]
  opensuse: [protobuf-devel]
  rhel: [protobuf-devel, protobuf-compiler]
  slackware: [protobuf]
  ubuntu: [libprotobuf-dev, protobuf-compiler, libprotoc-dev]
ps-engine:
  arch: [primesense-sensor]
  debian: [ps-engine]
  fedora: [openni-primesense]
  ubuntu: [ps-engine]
psmisc:
  alpine: [psmisc]
  arch: [psmisc]
  debian: [psmisc]
  fedora: [psmisc]
  freebsd: [psmisc]
  gentoo: [sys-process/psmisc]
  nixos: [psmisc]
  openembedded: [psmisc@openembedded-core]
  opensuse: [psmisc]
  rhel: [psmisc]
  ubuntu: [psmisc]
pstoedit:
  arch: [pstoedit]
  debian: [pstoedit]
  fedora: [pstoedit]
  gentoo: [media-gfx/pstoedit]
  nixos: [pstoedit]
  rhel: [pstoedit]
  ubuntu: [pstoedit]
psutils:
  arch: [psutils]
  debian: [psutils]
  fedora: [psutils]
  gentoo: [app-text/psutils]
  nixos: [psutils]
  openembedded: [psutils@meta-oe]
  ubuntu: [psutils]
pugixml-dev:
  arch: [pugixml]
  debian: [libpugixml-dev]
  fedora: [pugixml-devel]
  gentoo: [dev-libs/pugixml]
  nixos: [pugixml]
  openembedded: [pugixml@meta-oe]
  rhel: [pugixml-devel]
  ubuntu: [libpugixml-dev]
pulseaudio-utils:
  alpine: [pulseaudio-utils]
  arch: [libpulse]
  debian: [pulseaudio-utils]
  fedora: [pulseaudio-utils]
  gentoo: [libpulse]
  nixos: [libpulseaudio]
  opensuse: [pulseaudio]
  rhel: [pulseaudio-utils]
  ubuntu: [pulseaudio-utils]
pybind11-dev:
  arch: [pybind11]
  debian: [pybind11-dev]
  fedora: [pybind11-devel]
  freebsd: [pybind11]
  gentoo: [dev-python/pybind11]
  nixos: [python3Packages.pybind11]
  openembedded: [python3-pybind11@meta-python]
  rhel:
    '*': [pybind11-devel]
    '7': null
    '8': null
  ubuntu: [pybind11-dev]
pybind11-json-dev:
  debian: [pybind11-json-dev]
  fedora: [pybind11-json-devel]
  rhel: [pybind11-json-devel]
  ubuntu:
    '*': [pybind11-json-dev]
    focal: null
python-dev:
  arch: [python]
  debian: [python-dev]
  fedora: [python2-devel]
  nixos: [pythonPackages.python]
  rhel:
    '7': [python2-devel]
    '8': [python2-devel]
  ubuntu:
    '*': [python-dev]
    focal: [python2-dev]
qemu-user-static:
  arch: [qemu-user-static]
  debian: [qemu-user-static]
  fedora: [qemu-user-static]
  ubuntu: [qemu-user-static]
qhull-bin:
  arch: [qhull]
  debian: [qhull-bin]
  fedora: [qhull]
  gentoo: [media-libs/qhull]
  nixos: [qhull]
  ubuntu: [qhull-bin]
qml-module-qt-labs-folderlistmodel:
  arch: [qt5-declarative]
  debian: [qml-module-qt-labs-folderlistmodel]
  fedora: [qt5-qtdeclarative]
  nixos: [qt5.qtdeclarative]
  rhel: [qt5-qtdeclarative]
  ubuntu: [qml-module-qt-labs-folderlistmodel]
qml-module-qt-labs-platform:
  arch: [qt5-quickcontrols2]
  debian: [qml-module-qt-labs-platform]
  fedora: [qt5-qtquickcontrols2]
  gentoo: [dev-qt/qtquickcontrols2]
  nixos: [qt5.qtquickcontrols2]
  rhel: [qt5-qtquickcontrols2]
  ubuntu: [qml-module-qt-labs-platform]
qml-module-qt-labs-settings:
  arch: [qt5-declarative]
  debian: [qml-module-qt-labs-settings]
  fedora: [qt5-qtdeclarative]
  nixos: [qt5.qtdeclarative]
  rhel: [qt5-qtdeclarative]
  ubuntu: [qml-module-qt-labs-settings]
qml-module-qtcharts:
  arch: [qt5-charts]
  debian: [qml-module-qtcharts]
  fedora: [qt5-qtcharts]
  gentoo: [dev-qt/qtcharts]
  nixos: [qt5.qtcharts]
  rhel: [qt5-qtcharts]
  ubuntu: [qml-module-qtcharts]
qml-module-qtgraphicaleffects:
  arch: [qt5-graphicaleffects]
  debian: [qml-module-qtgraphicaleffects]
  fedora: [qt5-qtgraphicaleffects]
  nixos: [qt5.qtgraphicaleffects]
  rhel: [qt5-qtgraphicaleffects]
  ubuntu: [qml-module-qtgraphicaleffects]
qml-module-qtlocation:
  arch: [qt5-location]
  debian: [qml-module-qtlocation]
  fedora: [qt5-qtlocation]
  gentoo: [dev-qt/qtlocation]
  nixos: [qt5.qtlocation]
  rhel: [qt5-qtlocation]
  ubuntu: [qml-module-qtlocation]
qml-module-qtmultimedia:
  arch: [qt5-multimedia]
  debian: [qml-module-qtmultimedia]
  nixos: [qt5.qtmultimedia]
  ubuntu: [qml-module-qtmultimedia]
qml-module-qtpositioning:
  arch: [qt5-location]
  debian: [qml-module-qtpositioning]
  fedora: [qt5-qtlocation]
  gentoo: [dev-qt/qtpositioning]
  nixos: [qt5.qtpositioning]
  rhel: [qt5-qtlocation]
  ubuntu: [qml-module-qtpositioning]
qml-module-qtquick-controls:
  arch: [qt5-quickcontrols]
  debian: [qml-module-qtquick-controls]
  fedora: [qt5-qtquickcontrols]
  gentoo: [dev-qt/qtquickcontrols]
  nixos: [qt5.qtquickcontrols]
  rhel: [qt5-qtquickcontrols]
  ubuntu: [qml-module-qtquick-controls]
qml-module-qtquick-controls2:
  arch: [qt5-quickcontrols2]
  debian: [qml-module-qtquick-controls2]
  fedora: [qt5-qtquickcontrols2]
  nixos: [qt5.qtquickcontrols2]
  rhel: [qt5-qtquickcontrols2]
  ubuntu: [qml-module-qtquick-controls2]
qml-module-qtquick-dialogs:
  arch: [qt5-quickcontrols]
  debian: [qml-module-qtquick-dialogs]
  fedora: [qt5-qtquickcontrols]
  nixos: [qt5.qtquickcontrols]
  rhel: [qt5-qtquickcontrols]
  ubuntu: [qml-module-qtquick-dialogs]
qml-module-qtquick-extras:
  arch: [qt5-quickcontrols]
  debian: [qml-module-qtquick-extras]
  fedora: [qt5-qtquickcontrols]
  gentoo: [dev-qt/qtquickcontrols]
  nixos: [qt5.qtquickcontrols]
  openembedded: [qtquickcontrols2@meta-qt5]
  rhel: [qt5-qtquickcontrols]
  ubuntu: [qml-module-qtquick-extras]
qml-module-qtquick-layouts:
  arch: [qt5-declarative]
  debian: [qml-module-qtquick-layouts]
  fedora: [qt5-qtdeclarative]
  nixos: [qt5.qtdeclarative]
  rhel: [qt5-qtdeclarative]
  ubuntu: [qml-module-qtquick-layouts]
qml-module-qtquick-templates2:
  arch: [qt5-quickcontrols2]
  debian: [qml-module-qtquick-templates2]
  fedora: [qt5-qtquickcontrols2]
  nixos: [qt5.qtquickcontrols2]
  rhel: [qt5-qtquickcontrols2]
  ubuntu: [qml-module-qtquick-templates2]
qml-module-qtquick-window2:
  arch: [qt5-declarative]
  debian: [qml-module-qtquick-window2]
  fedora: [qt5-qtdeclarative]
  nixos: [qt5.qtdeclarative]
  rhel: [qt5-qtdeclarative]
  ubuntu: [qml-module-qtquick-window2]
qml-module-qtquick2:
  arch: [qt5-quickcontrols2]
  debian: [qml-module-qtquick2]
  fedora: [qt5-qtdeclarative]
  nixos: [qt5.qtquickcontrols2]
  rhel: [qt5-qtdeclarative]
  ubuntu: [qml-module-qtquick2]
qml6-module-qt-labs-folderlistmodel:
  arch: [qt6-declarative]
  debian: [qml6-module-qt-labs-folderlistmodel]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qt-labs-folderlistmodel]
    'focal': null
qml6-module-qt-labs-platform:
  arch: [qt6-declarative]
  debian: [qml6-module-qt-labs-platform]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qt-labs-platform]
    'focal': null
qml6-module-qt-labs-qmlmodels:
  arch: [qt6-declarative]
  debian: [qml6-module-qt-labs-qmlmodels]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qt-labs-qmlmodels]
    'focal': null
qml6-module-qt-labs-settings:
  arch: [qt6-declarative]
  debian: [qml6-module-qt-labs-settings]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qt-labs-settings]
    'focal': null
qml6-module-qt5compat-graphicaleffects:
  arch: [qt6-declarative]
  debian: [qml6-module-qt5compat-graphicaleffects]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qt5compat-graphicaleffects]
    'focal': null
qml6-module-qtcharts:
  arch: [qt6-declarative]
  debian: [qml6-module-qtcharts]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qtcharts]
    'focal': null
qml6-module-qtcore:
  arch: [qt6-declarative]
  debian: [qml6-module-qtcore]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qtcore]
    'focal': null
qml6-module-qtmultimedia:
  arch: [qt6-declarative, qt6-multimedia]
  debian: [qml6-module-qtmultimedia]
  fedora: [qt6-qtdeclarative, qt6-qtmultimedia]
  nixos: [qt6.qtdeclarative, qt6.qtmultimedia]
  rhel:
    '*': [qt6-qtdeclarative, qt6-qtmultimedia]
    '8': null
  ubuntu:
    '*': [qml6-module-qtmultimedia]
    'focal': null
qml6-module-qtpositioning:
  arch: [qt6-declarative]
  debian: [qml6-module-qtpositioning]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qtpositioning]
    'focal': null
qml6-module-qtqml:
  arch: [qt6-declarative]
  debian: [qml6-module-qtqml]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qtqml]
    'focal': null
qml6-module-qtqml-models:
  arch: [qt6-declarative]
  debian: [qml6-module-qtqml-models]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qtqml-models]
    'focal': null
qml6-module-qtqml-workerscript:
  arch: [qt6-declarative]
  debian: [qml6-module-qtqml-workerscript]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qtqml-workerscript]
    'focal': null
qml6-module-qtquick:
  arch: [qt6-declarative]
  debian: [qml6-module-qtquick]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qtquick]
    'focal': null
qml6-module-qtquick-controls:
  arch: [qt6-declarative]
  debian: [qml6-module-qtquick-controls]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qtquick-controls]
    'focal': null
qml6-module-qtquick-dialogs:
  arch: [qt6-declarative]
  debian: [qml6-module-qtquick-dialogs]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qtquick-dialogs]
    'focal': null
qml6-module-qtquick-layouts:
  arch: [qt6-declarative]
  debian: [qml6-module-qtquick-layouts]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qtquick-layouts]
    'focal': null
qml6-module-qtquick-templates:
  arch: [qt6-declarative]
  debian: [qml6-module-qtquick-templates]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qtquick-templates]
    'focal': null
qml6-module-qtquick-window:
  arch: [qt6-declarative]
  debian: [qml6-module-qtquick-window]
  fedora: [qt6-qtdeclarative]
  nixos: [qt6.qtdeclarative]
  rhel:
    '*': [qt6-qtdeclarative]
    '8': null
  ubuntu:
    '*': [qml6-module-qtquick-window]
    'focal': null
qrencode:
  arch: [qrencode]
  debian: [qrencode]
  fedora: [qrencode]
  gentoo: [media-gfx/qrencode]
  nixos: [qrencode]
  ubuntu: [qrencode]
qt-base-dev:
  alpine: [qt6-qtbase-dev]
  arch: [qt6-base]
  debian: [qt6-base-dev]
  fedora: [qt6-qtbase-devel]
  gentoo: ['dev-qt/qtcore:6', 'dev-qt/qtwidgets:6', 'dev-qt/qttest:6']
  nixos: [qt5or6.qtbase]
  openembedded: [qtbase@meta-qt6]
  opensuse:
    '*': [libqt6-qtbase-devel]
    '15.2': null
  rhel:
    '*': [qt6-qtbase-devel]
    '8': [qt5-qtbase-devel]
    '9': [qt5-qtbase-devel]
  slackware: [qt6]
  ubuntu:
    '*': [qt6-base-dev]
    'focal': null
    'jammy': [qtbase5-dev]
    'noble': [qtbase5-dev]
qt-svg-dev:
  alpine: [qt6-qtsvg-dev]
  arch: [qt6-svg]
  debian: [qt6-svg-dev]
  fedora: [qt6-qtsvg-devel]
  gentoo: ['dev-qt/qtsvg:6']
  nixos: [qt5or6.qtsvg]
  openembedded: [qtsvg@meta-qt6]
  rhel:
    '*': [qt6-qtsvg-devel]
    '8': [qt5-qtsvg-devel]
    '9': [qt5-qtsvg-devel]
  ubuntu:
    '*': [qt6-svg-dev]
    'focal': null
    'jammy': [libqt5svg5-dev]
    'noble': [libqt5svg5-dev]
qt4-dev-tools:
  debian: [qt4-dev-tools]
  fedora: [qt-devel]
  gentoo: ['dev-qt/assistant:4', 'dev-qt/linguist:4', 'dev-qt/pixeltool:4']
  nixos: [qt4]
  opensuse: [libqt4-devel-doc]
  ubuntu: [qt4-dev-tools]
qt4-linguist-tools:
  debian: [qt4-linguist-tools]
  fedora: [qt-devel]
  gentoo: [dev-qt/linguist-tools]
  ubuntu:
    '*': null
    bionic: [qt4-linguist-tools]
qt4-qmake:
  debian: [qt4-qmake]
  fedora: [qt-devel]
  freebsd: [qt4-qmake]
  gentoo: ['dev-qt/qtcore:4']
  macports: [qt4-mac]
  nixos: [qt4]
  opensuse: [libqt4-devel]
  rhel:
    '7': [qt-devel]
  ubuntu: [qt4-qmake]
qt5-image-formats-plugins:
  arch: [qt5-imageformats]
  debian: [qt5-image-formats-plugins]
  nixos: [qt5.qtimageformats]
  ubuntu: [qt5-image-formats-plugins]
qt5-qmake:
  alpine: [qt5-qtbase-dev]
  arch: [qt5-base]
  debian: [qt5-qmake]
  fedora: [qt5-qtbase-devel]
  freebsd: [qt5-buildtools, qt5-qmake]
  gentoo: ['dev-qt/qtcore:5']
  nixos: [qt5.qtbase]
  openembedded: [qtbase@meta-qt5]
  opensuse: [libqt5-qtbase-common-devel]
  rhel: [qt5-qtbase-devel]
  slackware: [qt5]
  ubuntu: [qt5-qmake]
qt6-5compat-dev:
  alpine: [qt6-qt5compat]
  arch: [qt6-5compat]
  debian: [qt6-5compat-dev]
  fedora: [qt6-qt5compat]
  gentoo: ['dev-qt/qt5compat:6']
  nixos: [qt6.qt5compat]
  openembedded: [qt5compat@meta-qt6]
  rhel:
    '*': [qt6-qt5compat-devel]
    '8': null
  ubuntu:
    '*': [qt6-5compat-dev]
    'focal': null
    'jammy': [libqt6core5compat6-dev]
qt6-base-dev:
  alpine: [qt6-qtbase-dev]
  arch: [qt6-base]
  debian: [qt6-base-dev]
  fedora: [qt6-qtbase-devel]
  gentoo: ['dev-qt/qtcore:6', 'dev-qt/qtwidgets:6', 'dev-qt/qttest:6']
  nixos: [qt6.qtbase]
  openembedded: [qtbase@meta-qt6]
  opensuse:
    '*': [libqt6-qtbase-devel]
    '15.2': null
  rhel:
    '*': [qt6-qtbase-devel]
    '8': null
  slackware: [qt6]
  ubuntu:
    '*': [qt6-base-dev]
    'focal': null
qt6-base-private-dev:
  alpine: [qt6-qtbase-private-dev]
  arch: [qt6-base]
  debian: [qt6-base-private-dev]
  fedora: [qt6-qtbase-private-devel]
  gentoo: ['dev-qt/qtbase:6']
  nixos: [qt6.qtbase]
  openembedded: [qtbase@meta-qt6]
  rhel:
    '*': [qt6-qtbase-private-devel]
    '8': null
  ubuntu:
    '*': [qt6-base-private-dev]
    'focal': null
qt6-connectivity-dev:
  alpine: [qt6-qtconnectivity-dev]
  arch: [qt6-connectivity]
  debian: [qt6-connectivity-dev]
  fedora: [qt6-qtconnectivity-devel]
  gentoo: ['dev-qt/qtconnectivity:6']
  rhel:
    '*': [qt6-qtconnectivity-devel]
    '8': null
  ubuntu:
    '*': [qt6-connectivity-dev]
    'focal': null
qt6-declarative-dev:
  arch: [qt6-declarative]
  debian: [qt6-declarative-dev]
  fedora: [qt6-qtdeclarative-devel]
  gentoo: ['dev-qt/qtdeclarative:6']
  nixos: [qt6.qtdeclarative]
  openembedded: [qtdeclarative@meta-qt6]
  rhel:
    '*': [qt6-qtdeclarative-devel]
    '8': null
  ubuntu:
    '*': [qt6-declarative-dev]
    'focal': null
qt6-declarative-private-dev:
  alpine: [qt6-qtdeclarative-private-dev]
  arch: [qt6-declarative]
  debian: [qt6-declarative-private-dev]
  fedora: [qt6-qtdeclarative-devel]
  gentoo: ['dev-qt/qtdeclarative:6']
  nixos: [qt6.qtdeclarative]
  openembedded: [qtdeclarative@meta-qt6]
  rhel:
    '*': [qt6-qtdeclarative-private-devel]
    '8': null
  ubuntu:
    '*': [qt6-declarative-private-dev]
    'focal': null
qt6-multimedia-dev:
  arch: [qt6-multimedia]
  debian: [qt6-multimedia-dev]
  fedora: [qt6-qtmultimedia-devel]
  gentoo: ['dev-qt/qtmultimedia:6']
  nixos: [qt6.qtmultimedia]
  openembedded: [qtmultimedia@meta-qt6]
  rhel:
    '*': [qt6-qtmultimedia-devel]
    '8': null
  ubuntu:
    '*': [qt6-multimedia-dev]
    'focal': null
qt6-qmake:
  alpine: [qt6-qtbase-dev]
  arch: [qt6-base]
  debian: [qmake6]
  fedora: [qt6-qtbase-devel]
  gentoo: ['dev-qt/qtcore:6']
  nixos: [qt6.qtbase]
  openembedded: [qtbase@meta-qt6]
  rhel:
    '*': [qt6-qtbase-devel]
    '8': null
  slackware: [qt6]
  ubuntu:
    '*': [qmake6]
    'focal': null
qt6-scxml-dev:
  arch: [qt6-scxml]
  debian: [qt6-scxml-dev]
  fedora: [qt6-qtscxml-devel]
  gentoo: ['dev-qt/qtscxml:6']
  nixos: [qt6.qtscxml]
  openembedded: [qtscxml@meta-qt6]
  rhel:
    '*': [qt6-qtscxml-devel]
    '8': null
  ubuntu:
    '*': [qt6-scxml-dev]
    'focal': null
qt6-svg-dev:
  alpine: [qt6-qtsvg-dev]
  arch: [qt6-svg]
  debian: [qt6-svg-dev]
  fedora: [qt6-qtsvg-devel]
  gentoo: ['dev-qt/qtsvg:6']
  nixos: [qt6.qtsvg]
  openembedded: [qtsvg@meta-qt6]
  rhel:
    '*': [qt6-qtsvg-devel]
    '8': null
  ubuntu:
    '*': [qt6-svg-dev]
    'focal': null
    'jammy': null
qt6-tools-dev:
  alpine: [qt6-qttools-dev]
  arch: [qt6-tools]
  debian:
    '*': [qt6-tools-dev]
    bullseye: null
  fedora: [qt6-qttools-devel]
  freebsd: [qt6-tools]
  gentoo: ['dev-qt/qttools:6']
  openembedded: [qttools@meta-qt6]
  osx:
    homebrew:
      packages: [qttools]
  rhel:
    '*': [qt6-qttools-devel]
    '8': null
  ubuntu:
    '*': [qt6-tools-dev]
    focal: null
qt6-websockets-dev:
  alpine: [qt6-qtwebsockets-dev]
  arch: [qt6-websockets]
  debian: [qt6-websockets-dev]
  fedora: [qt6-qtwebsockets-devel]
  gentoo: ['dev-qt/qtwebsockets:6']
  nixos: [qt6.qtwebsockets]
  openembedded: [qtwebsockets@meta-qt6]
  opensuse:
    '*': [qt6-websockets-devel]
    '15.2': null
  osx:
    homebrew:
      packages: [qtwebsockets]
  rhel:
    '*': [qt6-qtwebsockets-devel]
    '8': null
  slackware: [qt6]
  ubuntu:
    '*': [qt6-websockets-dev]
    'focal': null
    'jammy': null
qtbase5-dev:
  alpine: [qt5-qtbase-dev]
  arch: [qt5-base]
  debian: [qtbase5-dev]
  fedora: [qt5-qtbase-devel]
  freebsd: [qt5-core]
  gentoo: ['dev-qt/qtcore:5', 'dev-qt/qtwidgets:5', 'dev-qt/qttest:5']
  nixos: [qt5.qtbase]
  openembedded: [qtbase@meta-qt5]
  opensuse: [libqt5-qtbase-common-devel, libqt5-qtbase-devel]
  rhel: [qt5-qtbase-devel]
  slackware: [qt5]
  ubuntu: [qtbase5-dev]
qtbase5-private-dev:
  arch: [qt5-base]
  debian: [qtbase5-private-dev]
  fedora: [qt5-qtbase-private-devel]
  nixos: [qt5.qtbase]
  rhel: [qt5-qtbase-private-devel]
  ubuntu: [qtbase5-private-dev]
qtdeclarative5-dev:
  arch: [qt5-declarative]
  debian: [qtdeclarative5-dev]
  fedora: [qt5-qtdeclarative-devel]
  freebsd: [qt5-qml, qt5-quick]
  gentoo: ['dev-qt/qtdeclarative:5']
  nixos: [qt5.qtdeclarative]
  openembedded: [qtdeclarative@meta-qt5]
  rhel: [qt5-qtdeclarative-devel]
  ubuntu: [qtdeclarative5-dev]
qtmobility-dev:
  debian: [qtmobility-dev]
  fedora: [qt-mobility-devel]
  gentoo: [dev-qt/qt-mobility]
  ubuntu: [qtmobility-dev]
qtmultimedia5-dev:
  arch: [qt5-multimedia]
  debian: [qtmultimedia5-dev]
  fedora: [qt5-qtmultimedia-devel]
  freebsd: [qt5-multimedia]
  gentoo: ['dev-qt/qtmultimedia:5']
  nixos: [qt5.qtmultimedia]
  openembedded: [qtmultimedia@meta-qt5]
  rhel: [qt5-qtmultimedia-devel]
  ubuntu: [qtmultimedia5-dev]
qtpositioning5-dev:
  arch: [qt5-location]
  debian: [qtpositioning5-dev]
  nixos: [qt5.qtpositioning]
  ubuntu: [qtpositioning5-dev]
qtquickcontrols2-5-dev:
  arch: [qt5-quickcontrols2]
  debian: [qtquickcontrols2-5-dev]
  fedora: [qt5-qtquickcontrols2-devel]
  gentoo: [dev-qt/qtquickcontrols2]
  nixos: [qt5.qtquickcontrols]
  rhel: [qt5-qtquickcontrols2-devel]
  ubuntu: [qtquickcontrols2-5-dev]
qttools5-dev:
  arch: [qt5-tools]
  debian: [qttools5-dev]
  fedora: [qt5-qttools-devel]
  nixos: [qt5.qttools]
  rhel: [qt5-qttools-devel]
  ubuntu: [qttools5-dev]
qttools5-dev-tools:
  arch: [qt5-tools]
  debian: [qttools5-dev-tools]
  fedora: [qt5-qttools-devel]
  nixos: [qt5.qttools.dev]
  openembedded: [qttools@meta-qt5]
  rhel: [qt5-qttools-devel]
  ubuntu: [qttools5-dev-tools]
qtwebengine5-dev:
  arch: [qt5-webengine]
  debian: [qtwebengine5-dev]
  fedora: [qt5-qtwebengine-devel]
  gentoo: [dev-qt/qtwebengine]
  nixos: [libsForQt5.qt5.qtwebengine]
  rhel: [qt5-qtwebengine-devel]
  ubuntu: [qtwebengine5-dev]
r-base:
  arch: [r]
  debian: [r-base]
  fedora: [R]
  gentoo: [dev-lang/R]
  ubuntu: [r-base]
r-base-dev:
  arch: [r]
  debian: [r-base-dev]
  fedora: [R-devel]
  gentoo: [dev-lang/R]
  ubuntu: [r-base-dev]
range-v3:
  arch: [range-v3]
  debian:
    '*': [librange-v3-dev]
    stretch: null
  fedora: [range-v3-devel]
  gentoo: [dev-cpp/range-v3]
  nixos: [range-v3]
  openembedded: [range-v3@meta-ros2]
  osx:
    homebrew:
      packages: [range-v3]
  rhel:
    '*': [range-v3-devel]
    '7': null
  ubuntu:
    '*': [librange-v3-dev]
rapidjson-dev:
  arch: [rapidjson]
  debian: [rapidjson-dev]
  fedora: [rapidjson-devel]
  gentoo: [dev-libs/rapidjson]
  nixos: [rapidjson]
  openembedded: [rapidjson@meta-oe]
  rhel: [rapidjson-devel]
  ubuntu: [rapidjson-dev]
rclone:
  alpine: [rclone]
  arch: [rclone]
  debian: [rclone]
  fedora: [rclone]
  opensuse: [rclone]
  rhel: [rclone]
  ubuntu: [rclone]
readline-dev:
  arch: [readline]
  debian: [libreadline-dev]
  fedora: [readline-devel]
  gentoo: [sys-libs/readline]
  nixos: [readline]
  ubuntu: [libreadline-dev]
recode:
  arch: [recode]
  debian: [recode]
  fedora: [recode-devel]
  gentoo: [app-text/recode]
  nixos: [recode]
  ubuntu: [recode]
recordmydesktop:
  arch: [recordmydesktop]
  debian: [recordmydesktop]
  gentoo: [media-video/recordmydesktop]
  ubuntu: [recordmydesktop]
redis-server:
  arch: [redis]
  debian: [redis-server]
  fedora: [redis]
  gentoo: [dev-db/redis]
  nixos: [redis]
  ubuntu: [redis-server]
robin-map-dev:
  alpine: [robin-map]
  arch: [robin-map]
  debian: [robin-map-dev]
  fedora: [robin-map-devel]
  gentoo: [robin-map]
  nixos: [robin-map]
  opensuse: [robin-map-devel]
  osx:
    homebrew:
      packages: [robin-map]
  rhel: [robin-map-devel]
  ubuntu: [robin-map-dev]
robotino-api2:
  ubuntu: [robotino-api2]
rsync:
  arch: [rsync]
  debian: [rsync]
  fedora: [rsync]
  gentoo: [net-misc/rsync]
  nixos: [rsync]
  openembedded: [rsync@openembedded-core]
  opensuse: [rsync]
  ubuntu: [rsync]
rsyslog:
  alpine: [rsyslog]
  debian: [rsyslog]
  fedora: [rsyslog]
  gentoo: [app-admin/rsyslog]
  nixos: [rsyslog]
  openembedded: [rsyslog@meta-oe]
  opensuse: [rsyslog]
  rhel: [rsyslog]
  ubuntu: [rsyslog]
rt-tests:
  arch: [rt-tests]
  debian: [rt-tests]
  fedora: [rt-tests]
  gentoo: [dev-util/rt-tests]
  nixos: [rt-tests]
  openembedded: [rt-tests@openembedded-core]
  opensuse: [rt-tests]
  ubuntu: [rt-tests]
rti-connext-dds-5.3.1:
  nixos: []
  ubuntu:
    bionic: [rti-connext-dds-5.3.1]
    focal: [rti-connext-dds-5.3.1]
rti-connext-dds-6.0.1:
  nixos: []
  ubuntu:
    '*': [rti-connext-dds-6.0.1]
    bionic: null
rti-connext-dds-7.3.0:
  debian:
    '*': [rti-connext-dds-7.3.0-ros]
    bullseye: null
  nixos: []
  ubuntu:
    '*': [rti-connext-dds-7.3.0-ros]
    focal: null
    jammy: null
rti-connext-dds-7.7.0:
  debian:
    '*': [rti-connext-dds-7.7.0-ros]
    bookworm: null
  nixos: []
  ubuntu:
    '*': [rti-connext-dds-7.7.0-ros]
    focal: null
    jammy: null
rtklib:
  debian: [rtklib]
  fedora: [rtklib]
  opensuse:
    '*': [rtklib]
    '15.2': null
  ubuntu: [rtklib]
rtmidi:
  arch: [rtmidi]
  debian: [librtmidi-dev]
  fedora: [rtmidi-devel]
  nixos: [rtmidi]
  ubuntu: [librtmidi-dev]
rustc:
  arch: [rust]
  debian: [rustc]
  fedora: [rust]
  opensuse: [rust]
  rhel: [rust]
  ubuntu: [rustc]
sbcl:
  alpine: [sbcl]
  arch: [sbcl]
  debian: [sbcl]
  fedora: [sbcl]
  freebsd: [sbcl]
  gentoo: [dev-lisp/sbcl]
  macports: [sbcl]
  nixos: [sbcl]
  opensuse: [sbcl]
  rhel:
    '*': null
    '7': [sbcl]
  slackware: [sbcl]
  ubuntu: [sbcl]
scons:
  arch: [scons]
  debian: [scons]
  fedora: [scons]
  freebsd: [scons]
  gentoo: [dev-build/scons]
  macports: [scons]
  nixos: [scons]
  opensuse: [scons]
  ubuntu: [scons]
screen:
  arch: [screen]
  debian: [screen]
  fedora: [screen]
  gentoo: [app-misc/screen]
  nixos: [screen]
  openembedded: [screen@openembedded-core]
  ubuntu: [screen]
sdformat:
  debian: [libsdformat-dev]
  fedora: [sdformat-devel]
  gentoo: [dev-libs/sdformat]
  nixos: [sdformat]
  openembedded: [sdformat@meta-ros-common]
  rhel:
    '7': [sdformat-devel]
  ubuntu:
    bionic: [libsdformat6-dev]
    focal: [libsdformat9-dev]
    jammy: [libsdformat-dev]
sdformat11:
  debian:
    buster: [libsdformat11-dev]
  nixos: [sdformat_11]
  ubuntu:
    focal: [libsdformat11-dev]
sdformat12:
  debian:
    buster: [libsdformat12-dev]
  nixos: [sdformat_12]
  ubuntu:
    focal: [libsdformat12-dev]
    jammy: [libsdformat12-dev]
sdformat13:
  gentoo: ['dev-libs/sdformat:13']
  nixos: [sdformat_13]
sdl:
  arch: [sdl12-compat]
  debian: [libsdl1.2-dev]
  fedora: [SDL-devel]
  gentoo: [media-libs/libsdl]
  macports: [libsdl]
  nixos: [SDL]
  openembedded: [libsdl@meta-oe]
  opensuse: [libSDL-devel]
  rhel: [SDL-devel]
  ubuntu: [libsdl1.2-dev]
sdl-gfx:
  arch: [sdl_gfx]
  debian: [libsdl-gfx1.2-dev]
  fedora: [SDL_gfx]
  gentoo: [media-libs/sdl-gfx]
  nixos: [SDL_gfx]
  ubuntu: [libsdl-gfx1.2-dev]
sdl-image:
  arch: [sdl_image]
  debian: [libsdl-image1.2-dev]
  fedora: [SDL_image-devel]
  freebsd: [sdl_image]
  gentoo: [media-libs/sdl-image]
  macports: [libsdl_image]
  nixos: [SDL_image]
  openembedded: [libsdl-image@meta-oe]
  opensuse: [libSDL_image-devel]
  rhel:
    '7': [SDL_image-devel]
  ubuntu: [libsdl-image1.2-dev]
sdl-mixer:
  arch: [sdl_mixer]
  debian: [libsdl-mixer1.2-dev]
  fedora: [SDL_mixer-devel]
  gentoo: [media-libs/sdl-mixer]
  macports: [libsdl_mixer]
  nixos: [SDL_mixer]
  ubuntu: [libsdl-mixer1.2-dev]
sdl-ttf:
  arch: [sdl_ttf]
  debian: [libsdl-ttf2.0-dev]
  fedora: [SDL_ttf]
  gentoo: [media-libs/sdl-ttf]
  nixos: [SDL_ttf]
  ubuntu: [libsdl-ttf2.0-dev]
sdl2:
  arch: [sdl2]
  debian: [libsdl2-dev]
  fedora: [SDL2-devel]
  gentoo: [media-libs/libsdl2]
  nixos: [SDL2]
  openembedded: [libsdl2@openembedded-core]
  rhel: [SDL2-devel]
  ubuntu: [libsdl2-dev]
sdl2-image:
  arch: [sdl2_image]
  debian: [libsdl2-image-dev]
  fedora: [SDL2_image-devel]
  nixos: [SDL2_image]
  rhel:
    '7': [SDL2_image-devel]
  ubuntu: [libsdl2-image-dev]
sdl2-mixer:
  arch: [sdl2_mixer]
  debian: [libsdl2-mixer-dev]
  fedora: [SDL2_mixer-devel]
  ubuntu: [libsdl2-mixer-dev]
sdl2-ttf:
  arch: [sdl2_ttf]
  debian: [libsdl2-ttf-dev]
  fedora: [SDL2_ttf-devel]
  gentoo: [media-libs/sdl2-ttf]
  nixos: [SDL2_ttf]
  ubuntu: [libsdl2-ttf-dev]
semgrep:
  debian:
    pip:
      packages: [semgrep]
  osx:
    homebrew:
      packages: [semgrep]
  ubuntu:
    pip:
      packages: [semgrep]
setserial:
  debian: [setserial]
  fedora: [setserial]
  gentoo: [sys-apps/setserial]
  nixos: [setserial]
  openembedded: [setserial@openembedded-core]
  ubuntu: [setserial]
sfml-dev:
  arch: [sfml]
  debian: [libsfml-dev]
  fedora: [SFML-devel]
  gentoo: [media-libs/libsfml]
  nixos: [sfml]
  ubuntu: [libsfml-dev]
simde:
  arch: [simde]
  debian:
    '*': [libsimde-dev]
    buster: null
  fedora: [simde-devel]
  nixos: [simde]
  openembedded: [simde@meta-ros2]
  rhel:
    '*': [simde-devel]
    '9': null
  ubuntu:
    '*': [libsimde-dev]
    bionic: null
    focal: null
sixad:
  ubuntu: [sixad]
slime:
  arch: [emacs-slime]
  debian: [slime]
  fedora: [emacs-slime]
  gentoo: [app-emacs/slime]
  nixos: [emacsPackages.slime]
  ubuntu: [slime]
smartmontools:
  arch: [smartmontools]
  debian: [smartmontools]
  fedora: [smartmontools]
  gentoo: [sys-apps/smartmontools]
  nixos: [smartmontools]
  openembedded: [smartmontools@meta-oe]
  ubuntu: [smartmontools]
smbclient:
  arch: [smbclient]
  debian: [smbclient]
  fedora: [samba-client]
  gentoo: [net-fs/samba]
  nixos: [samba]
  ubuntu: [smbclient]
snappy:
  arch: [snappy]
  debian: [libsnappy-dev]
  fedora: [snappy-devel]
  gentoo: [app-arch/snappy]
  nixos: [snappy]
  rhel: [snappy-devel]
  ubuntu: [libsnappy-dev]
socat:
  arch: [socat]
  debian: [socat]
  fedora: [socat]
  gentoo: [net-misc/socat]
  nixos: [socat]
  openembedded: [socat@openembedded-core]
  rhel: [socat]
  ubuntu: [socat]
sound-theme-freedesktop:
  arch: [sound-theme-freedesktop]
  debian: [sound-theme-freedesktop]
  fedora: [sound-theme-freedesktop]
  gentoo: [x11-themes/sound-theme-freedesktop]
  nixos: [sound-theme-freedesktop]
  openembedded: [sound-theme-freedesktop@meta-oe]
  ubuntu: [sound-theme-freedesktop]
sox:
  arch: [sox]
  debian: [sox]
  fedora: [sox]
  gentoo: [media-sound/sox]
  nixos: [sox]
  openembedded: [sox@meta-multimedia]
  ubuntu: [sox]
spacenavd:
  debian: [spacenavd]
  fedora: [spacenavd]
  gentoo: [app-misc/spacenavd]
  nixos: [spacenavd]
  rhel: [spacenavd]
  ubuntu: [spacenavd]
sparsehash:
  arch: [sparsehash]
  debian: [libsparsehash-dev]
  fedora: [sparsehash-devel]
  gentoo: [dev-cpp/sparsehash]
  nixos: [sparsehash]
  ubuntu: [libsparsehash-dev]
spatialite-bin:
  debian: [spatialite-bin]
  fedora: [spatialite-tools]
  gentoo: [dev-db/spatialite-tools]
  nixos: [spatialite-tools]
  ubuntu: [spatialite-bin]
spdlog:
  alpine: [spdlog-dev]
  arch: [spdlog]
  debian: [libspdlog-dev]
  fedora: [spdlog-devel]
  freebsd: [spdlog]
  gentoo: [dev-libs/spdlog]
  nixos: [spdlog]
  openembedded: [spdlog@meta-oe]
  rhel: [spdlog-devel]
  ubuntu: [libspdlog-dev]
speech-dispatcher:
  arch: [speech-dispatcher]
  debian: [speech-dispatcher]
  fedora: [speech-dispatcher]
  gentoo: [app-accessibility/speech-dispatcher]
  nixos: [speechd]
  ubuntu: [speech-dispatcher]
speex:
  arch: [speex]
  debian: [speex]
  fedora: [speex, speex-tools, speexdsp]
  gentoo: [media-libs/speex]
  nixos: [speex]
  openembedded: [speex@openembedded-core]
spirv-headers:
  arch: [spirv-headers]
  debian: [spirv-headers]
  fedora: [spirv-headers-devel]
  gentoo: [dev-util/spirv-headers]
  nixos: [spirv-headers]
  openembedded: [spirv-headers@openembedded-core]
  rhel: [spirv-headers-devel]
  ubuntu:
    '*': [spirv-headers]
    bionic: null
spirv-tools:
  arch: [spirv-tools]
  debian: [spirv-tools]
  fedora: [spirv-tools, spirv-tools-devel, spirv-tools-libs]
  gentoo: [dev-util/spirv-tools]
  nixos: [spirv-tools]
  openembedded: [spirv-tools@openembedded-core]
  rhel: [spirv-tools, spirv-tools-devel, spirv-tools-libs]
  ubuntu:
    '*': [spirv-tools]
    bionic: null
sqlite3:
  arch: [sqlite]
  debian: [sqlite3]
  fedora: [sqlite]
  gentoo: [=dev-db/sqlite-3*]
  nixos: [sqlite]
  openembedded: [sqlite3@openembedded-core]
  rhel: [sqlite]
  ubuntu: [sqlite3]
ssh-askpass:
  arch: [x11-ssh-askpass]
  debian: [ssh-askpass]
  fedora: [x11-ssh-askpass]
  gentoo: [net-misc/x11-ssh-askpass]
  ubuntu: [ssh-askpass]
ssh-askpass-gnome:
  debian: [ssh-askpass-gnome]
  fedora: [openssh-askpass]
  gentoo: [net-misc/ssh-askpass-fullscreen]
  ubuntu: [ssh-askpass-gnome]
sshpass:
  debian: [sshpass]
  fedora: [sshpass]
  gentoo: [net-misc/sshpass]
  nixos: [sshpass]
  ubuntu: [sshpass]
stm32flash:
  alpine: [stm32flash]
  debian: [stm32flash]
  gentoo: [dev-embedded/stm32flash]
  nixos: [stm32flash]
  opensuse: [stm32flash]
  osx:
    homebrew:
      packages: [stm32flash]
  ubuntu: [stm32flash]
stress:
  arch: [stress]
  debian: [stress]
  fedora: [stress]
  freebsd: [stress]
  gentoo: [app-benchmarks/stress]
  nixos: [stress]
  ubuntu: [stress]
stress-ng:
  alpine: [stress-ng]
  arch: [stress-ng]
  debian: [stress-ng]
  fedora: [stress-ng]
  gentoo: [app-benchmarks/stress-ng]
  nixos: [stress-ng]
  opensuse: [stress-ng]
  osx:
    homebrew:
      packages: [stress-ng]
  rhel: [stress-ng]
  ubuntu: [stress-ng]
subversion:
  arch: [subversion]
  debian: [subversion]
  fedora: [subversion]
  freebsd: [subversion]
  gentoo: [dev-vcs/subversion]
  macports: [subversion]
  nixos: [subversion]
  openembedded: [subversion@openembedded-core]
  opensuse: [subversion]
  rhel: [subversion]
  ubuntu: [subversion]
suitesparse:
  arch: [suitesparse]
  debian: [libsuitesparse-dev]
  fedora: [suitesparse-devel]
  gentoo: [sci-libs/suitesparse]
  macports: [SuiteSparse]
  nixos: [suitesparse]
  openembedded: [suitesparse-cxsparse@meta-ros-common, suitesparse-cholmod@meta-ros-common]
  opensuse: [suitesparse-devel]
  rhel: [suitesparse-devel]
  ubuntu: [libsuitesparse-dev]
supervisor:
  arch: [supervisor]
  debian: [supervisor]
  fedora: [supervisor]
  gentoo: [app-admin/supervisor]
  ubuntu: [supervisor]
swi-prolog:
  arch: [swi-prolog]
  debian: [swi-prolog]
  fedora: [pl]
  gentoo: [dev-lang/swi-prolog]
  nixos: [swiProlog]
  ubuntu: [swi-prolog]
swi-prolog-clib:
  arch: [swi-prolog]
  debian:
    lenny: [swi-prolog-clib]
    woody: [swi-prolog-clib]
  fedora: [pl-devel]
swi-prolog-http:
  arch: [swi-prolog]
  debian:
    lenny: [swi-prolog-http]
  fedora: [pl]
swi-prolog-java:
  arch: [swi-prolog]
  debian: [swi-prolog-java]
  fedora: [pl-jpl]
  gentoo: ['dev-lang/swi-prolog[java]']
  ubuntu: [swi-prolog-java]
swi-prolog-odbc:
  arch: [swi-prolog]
  debian: [swi-prolog-odbc]
  fedora: [pl-odbc]
  gentoo: ['dev-lang/swi-prolog[odbc]']
  ubuntu: [swi-prolog-odbc]
swi-prolog-semweb:
  arch: [swi-prolog]
  fedora: [pl]
swi-prolog-sgml:
  arch: [swi-prolog]
  debian:
    lenny: [swi-prolog-sgml]
  fedora: [pl]
swi-prolog-xpce:
  arch: [swi-prolog]
  debian:
    woody: [swi-prolog-xpce]
  fedora: [pl-xpce]
swig:
  arch: [swig]
  debian: [swig]
  fedora: [swig]
  gentoo: [dev-lang/swig]
  nixos: [swig]
  openembedded: [swig@openembedded-core]
  rhel: [swig]
  ubuntu: [swig]
swig-wx:
  gentoo: [dev-lang/swig]
sysbench:
  alpine: [sysbench]
  arch: [sysbench]
  debian: [sysbench]
  fedora: [sysbench]
  gentoo: [app-benchmarks/sysbench]
  nixos: [sysbench]
  openembedded: [sysbench@meta-oe]
  opensuse: [sysbench]
  osx:
    homebrew:
      packages: [sysbench]
  rhel: [sysbench]
  ubuntu: [sysbench]
sysstat:
  arch: [sysstat]
  debian: [sysstat]
  fedora: [sysstat]
  gentoo: [app-admin/sysstat]
  nixos: [sysstat]
  openembedded: [sysstat@openembedded-core]
  ubuntu: [sysstat]
systemd:
  arch: [systemd]
  debian: [systemd]
  fedora: [systemd]
  gentoo: [sys-apps/systemd]
  nixos: [systemd]
  openembedded: [systemd@openembedded-core]
  opensuse: [systemd]
  osx:
    homebrew:
      packages: [systemd]
  rhel: [systemd]
  ubuntu: [systemd]
tango-icon-theme:
  alpine: [tango-icon-theme]
  debian: [tango-icon-theme]
  fedora: [tango-icon-theme]
  freebsd: [icons-tango]
  gentoo: [x11-themes/tango-icon-theme]
  macports: [tango-icon-theme]
  mandrake: [tango-icon-theme]
  nixos: [tango-icon-theme]
  openembedded: [adwaita-icon-theme@openembedded-core]
  opensuse: [tango-icon-theme]
  rhel: [tango-icon-theme]
  slackware: [tango-icon-theme]
  ubuntu: [tango-icon-theme]
tap-plugins:
  debian: [tap-plugins]
  fedora: [ladspa-tap-plugins]
  gentoo: [media-plugins/tap-plugins]
tar:
  arch: [libtar]
  debian: [libtar-dev]
  fedora: [libtar-devel]
  freebsd: [libtar]
  gentoo: [dev-libs/libtar]
  macports: [libtar]
  nixos: [libtar]
  openembedded: [tar@openembedded-core]
  opensuse: [libtar-devel]
  rhel:
    '*': null
    '7': [libtar-devel]
  ubuntu: [libtar-dev]
tbb:
  arch: [intel-oneapi-tbb]
  debian: [libtbb-dev]
  fedora: [tbb-devel]
  gentoo: [dev-cpp/tbb]
  macports: [tbb]
  nixos: [onetbb]
  openembedded: [tbb@meta-oe]
  opensuse: [tbb-devel]
  rhel: [tbb-devel]
  ubuntu: [libtbb-dev]
tcsh:
  arch: [tcsh]
  debian: [tcsh]
  fedora: [tcsh]
  gentoo: [app-shells/tcsh]
  nixos: [tcsh]
  openembedded: [tcsh@meta-oe]
  ubuntu: [tcsh]
terminator:
  arch: [terminator]
  debian: [terminator]
  fedora: [terminator]
  gentoo: [x11-terms/terminator]
  nixos: [terminator]
  ubuntu: [terminator]
tesseract-ocr:
  arch: [tesseract]
  debian: [tesseract-ocr]
  fedora: [tesseract-devel]
  gentoo: [app-text/tesseract]
  ubuntu: [tesseract-ocr]
tesseract-ocr-jpn:
  arch: [tesseract-data-jpn]
  debian: [tesseract-ocr-jpn]
  fedora: [tesseract-langpack-jpn]
  rhel: [tesseract-langpack-jpn]
  ubuntu: [tesseract-ocr-jpn]
texlive-fonts-extra:
  arch: [texlive-fontsextra]
  debian: [texlive-fonts-extra]
  fedora: [texlive-bbm, texlive-bbm-macros]
  gentoo: [dev-texlive/texlive-fontsextra]
  macports: [texlive-fonts-extra]
  ubuntu: [texlive-fonts-extra]
texlive-fonts-recommended:
  arch: [texlive-fontsrecommended]
  debian: [texlive-fonts-recommended]
  fedora: [texlive-times, texlive-helvetic]
  gentoo: [dev-texlive/texlive-fontsrecommended]
  macports: [texlive-fonts-recommended]
  ubuntu: [texlive-fonts-recommended]
texlive-full:
  debian: [texlive-full]
  gentoo: [app-text/texlive]
  ubuntu: [texlive-full]
texlive-latex-base:
  arch: [texlive-basic]
  debian: [texlive-latex-base]
  fedora: [texlive-latex, texlive-parskip]
  gentoo: [dev-texlive/texlive-latex]
  macports: [texlive]
  opensuse: [texlive-latex, texlive-parskip]
  ubuntu: [texlive-latex-base]
texlive-latex-extra:
  arch: [texlive-latexextra]
  debian: [texlive-latex-extra]
  fedora: [texlive-titlesec, texlive-wrapfig, texlive-multirow, texlive-fancybox]
  gentoo: [dev-texlive/texlive-latexextra]
  opensuse: [texlive-titlesec, texlive-wrapfig, texlive-multirow, texlive-fancybox]
  ubuntu: [texlive-latex-extra]
texlive-latex-recommended:
  arch: [texlive-latexrecommended]
  debian: [texlive-latex-recommended]
  fedora: [texlive-framed, texlive-threeparttable, texlive-ec, texlive-mdwtools]
  gentoo: [dev-texlive/texlive-latexrecommended]
  macports: [texlive-latex-recommended]
  opensuse: [texlive-framed, texlive-threeparttable, texlive-ec, texlive-mdwtools]
  ubuntu: [texlive-latex-recommended]
texmaker:
  arch: [texmaker]
  debian: [texmaker]
  fedora: [texmaker]
  gentoo: [app-office/texmaker]
  nixos: [texmaker]
  ubuntu: [texmaker]
tftp-hpa:
  alpine: [tftp-hpa]
  arch: [tftp-hpa]
  debian: [tftp-hpa]
  fedora: [tftp]
  gentoo: [net-ftp/tftp-hpa]
  nixos: [tftp-hpa]
  ubuntu: [tftp-hpa]
tiled:
  alpine: [tiled]
  arch: [tiled]
  debian: [tiled]
  fedora: [tiled]
  nixos: [tiled]
  opensuse: [tiled]
  ubuntu: [tiled]
time:
  arch: [time]
  debian: [time]
  fedora: [time]
  gentoo: [sys-process/time]
  nixos: [time]
  openembedded: [time@openembedded-core]
  opensuse: [time]
  ubuntu: [time]
tinyxml:
  alpine: [tinyxml-dev]
  arch: [tinyxml]
  debian: [libtinyxml-dev]
  fedora: [tinyxml-devel]
  freebsd: [tinyxml]
  gentoo: [dev-libs/tinyxml]
  macports: [tinyxml]
  nixos: [tinyxml]
  openembedded: [libtinyxml@meta-oe]
  opensuse: [tinyxml-devel]
  rhel: [tinyxml-devel]
  slackware: [tinyxml]
  ubuntu: [libtinyxml-dev]
tinyxml2:
  alpine: [tinyxml2-dev]
  arch: [tinyxml2]
  debian: [libtinyxml2-dev]
  fedora: [tinyxml2-devel]
  freebsd: [tinyxml2]
  gentoo: [dev-libs/tinyxml2]
  nixos: [tinyxml-2]
  openembedded: [libtinyxml2@meta-oe]
  opensuse: [tinyxml2-devel]
  rhel: [tinyxml2-devel]
  ubuntu: [libtinyxml2-dev]
tix:
  debian: [tix]
  fedora: [tix]
  gentoo: [dev-tcltk/tix]
  nixos: [tix]
  ubuntu: [tix]
tmux:
  arch: [tmux]
  debian: [tmux]
  fedora: [tmux]
  gentoo: [app-misc/tmux]
  nixos: [tmux]
  openembedded: [tmux@meta-oe]
  ubuntu: [tmux]
touchegg:
  arch: [touchegg]
  fedora: [touchegg]
  nixos: [touchegg]
  ubuntu: [touchegg]
trang:
  debian: [trang]
  gentoo: [app-text/trang]
  rhel:
    '7': [trang]
  ubuntu: [trang]
tree:
  arch: [tree]
  debian: [tree]
  fedora: [tree]
  gentoo: [app-text/tree]
  nixos: [tree]
  openembedded: [tree@meta-oe]
  ubuntu: [tree]
tshark:
  alpine: [tshark]
  arch: [wireshark-cli]
  debian: [tshark]
  fedora: [wireshark-cli]
  nixos: [tshark]
  rhel: [wireshark-cli]
  ubuntu: [tshark]
ttf-kochi-gothic:
  debian: [ttf-kochi-gothic]
  gentoo: [media-fonts/kochi-substitute]
  ubuntu: [ttf-kochi-gothic]
ttf-kochi-mincho:
  debian: [ttf-kochi-mincho]
  gentoo: [media-fonts/kochi-substitute]
  ubuntu: [ttf-kochi-mincho]
ttf-mscorefonts-installer:
  debian: [ttf-mscorefonts-installer]
  gentoo: [media-fonts/corefonts]
ttf-sazanami-gothic:
  arch: [ttf-sazanami]
  debian: [ttf-sazanami-gothic]
  fedora: [sazanami-gothic-fonts]
  gentoo: [media-fonts/sazanami]
  ubuntu: [ttf-sazanami-gothic]
ttf-sazanami-mincho:
  arch: [ttf-sazanami]
  debian: [ttf-sazanami-mincho]
  fedora: [sazanami-mincho-fonts]
  gentoo: [media-fonts/sazanami]
  ubuntu: [ttf-sazanami-mincho]
udev:
  arch: [systemd]
  debian: [udev]
  fedora: [systemd-udev]
  gentoo: [sys-fs/udev]
  nixos: [udev]
  openembedded: [udev@openembedded-core]
  rhel: [systemd]
  ubuntu: [udev]
udhcpc:
  debian: [udhcpc]
  ubuntu: [udhcpc]
uhubctl:
  alpine: [uhubctl]
  debian: [uhubctl]
  fedora: [uhubctl]
  gentoo: [sys-power/uhubctl]
  nixos: [uhubctl]
  opensuse: [uhubctl]
  osx:
    homebrew:
      packages: [uhubctl]
  rhel: [uhubctl]
  ubuntu: [uhubctl]
unclutter:
  debian: [unclutter]
  nixos: [unclutter]
  ubuntu: [unclutter]
uncrustify:
  alpine: [uncrustify]
  arch: [uncrustify]
  debian: [uncrustify]
  fedora: [uncrustify]
  freebsd: [uncrustify]
  gentoo: [dev-util/uncrustify]
  nixos: [uncrustify]
  openembedded: [uncrustify@meta-ros-common]
  osx:
    homebrew:
      packages: [uncrustify]
  rhel: [uncrustify]
  ubuntu: [uncrustify]
unison:
  arch: [unison]
  debian: [unison]
  gentoo: [net-misc/unison]
  nixos: [unison]
  ubuntu: [unison]
unison-gui:
  arch: [unison]
  debian: [unison-gtk]
  gentoo: ['net-misc/unison[gtk]']
  ubuntu: [unison-gtk]
unoconv:
  arch: [unoconv]
  debian: [unoconv]
  fedora: [unoconv]
  gentoo: [app-office/unoconv]
  nixos: [unoconv]
  ubuntu: [unoconv]
unrar:
  arch: [unrar]
  debian: [unrar]
  fedora: [unrar]
  gentoo: [app-arch/unrar]
  nixos: [unrar]
  ubuntu: [unrar]
unzip:
  arch: [unzip]
  debian: [unzip]
  fedora: [unzip]
  freebsd: [unzip]
  gentoo: [app-arch/unzip]
  macports: [unzip]
  nixos: [unzip]
  openembedded: [unzip@openembedded-core]
  opensuse: [unzip]
  rhel: [unzip]
  slackware:
    slackpkg:
      packages: [infozip]
  ubuntu: [unzip]
usbutils:
  arch: [usbutils]
  debian: [usbutils]
  fedora: [usbutils]
  gentoo: [sys-apps/usbutils]
  macports: [usbutils]
  nixos: [usbutils]
  openembedded: [usbutils@openembedded-core]
  osx:
    homebrew:
      packages: [lsusb]
  ubuntu: [usbutils]
util-linux:
  arch: [util-linux]
  debian:
    '*': [util-linux]
    stretch: [setpriv, util-linux]
  fedora: [util-linux]
  gentoo: [sys-apps/util-linux]
  macports: [util-linux]
  nixos: [util-linux]
  openembedded: [util-linux@openembedded-core]
  ubuntu:
    '*': [util-linux]
    bionic: [setpriv, util-linux]
uuid:
  arch: [util-linux]
  debian: [uuid-dev]
  fedora: [libuuid-devel]
  freebsd: [e2fsprogs-libuuid]
  gentoo: [dev-libs/ossp-uuid]
  macports: [ossp-uuid]
  nixos: [util-linux]
  openembedded: [util-linux@openembedded-core]
  opensuse: [libuuid-devel]
  rhel: [libuuid-devel]
  slackware:
    slackpkg:
      packages: [util-linux]
  ubuntu: [uuid-dev]
uvcdynctrl:
  debian: [uvcdynctrl]
  fedora: [uvcdynctrl]
  nixos: [uvcdynctrl]
  ubuntu: [uvcdynctrl]
v4l-utils:
  arch: [v4l-utils]
  debian: [v4l-utils]
  fedora: [v4l-utils]
  gentoo: [media-tv/v4l-utils]
  nixos: [v4l-utils]
  openembedded: [v4l-utils@meta-oe]
  rhel:
    '7': [v4l-utils]
  ubuntu: [v4l-utils]
valgrind:
  arch: [valgrind]
  debian: [valgrind]
  fedora: [valgrind]
  gentoo: [dev-debug/valgrind]
  nixos: [valgrind]
  ubuntu: [valgrind]
vim:
  arch: [vim]
  debian: [vim]
  fedora: [vim-enhanced]
  gentoo: [app-editors/vim]
  nixos: [vim]
  openembedded: [vim@openembedded-core]
  ubuntu: [vim]
vlc:
  arch: [vlc]
  debian: [vlc]
  fedora: [vlc]
  gentoo: [media-video/vlc]
  nixos: [vlc]
  openembedded: [vlc@meta-multimedia]
  ubuntu: [vlc]
vorbis-tools:
  arch: [vorbis-tools]
  debian: [vorbis-tools]
  fedora: [vorbis-tools]
  gentoo: [media-sound/vorbis-tools]
  nixos: [vorbis-tools]
  openembedded: [vorbis-tools@meta-multimedia]
  ubuntu: [vorbis-tools]
wayland:
  arch: [wayland]
  debian: [libwayland-client0, libwayland-cursor0, libwayland-egl1]
  fedora: [libwayland-client, libwayland-cursor, libwayland-egl]
  nixos: [wayland]
  openembedded: [wayland@openembedded-core]
  rhel: [libwayland-client, libwayland-cursor, libwayland-egl]
  ubuntu: [libwayland-client0, libwayland-cursor0, libwayland-egl1]
wayland-dev:
  arch: [wayland, wayland-protocols]
  debian: [libwayland-dev, wayland-protocols]
  fedora: [wayland-devel, wayland-protocols-devel]
  nixos: [wayland]
  openembedded: [wayland@openembedded-core]
  rhel: [wayland-devel, wayland-protocols-devel]
  ubuntu: [libwayland-dev, wayland-protocols]
websockify:
  alpine: [websockify]
  arch: null
  debian: [websockify]
  fedora: [python3-websockify]
  freebsd: [py312-websockify]
  gentoo: [dev-python/websockify]
  nixos: [python313Packages.websockify]
  openembedded: null
  opensuse: [python-websockify]
  rhel: [python3-websockify]
  ubuntu: [websockify]
wget:
  arch: [wget]
  debian: [wget]
  fedora: [wget]
  freebsd: [wget]
  gentoo: [net-misc/wget]
  macports: [wget]
  nixos: [wget]
  openembedded: [wget@openembedded-core]
  opensuse: [wget]
  osx:
    homebrew:
      packages: [wget]
  rhel: [wget]
  ubuntu: [wget]
wireguard:
  arch: [wireguard-tools]
  debian:
    '*': [wireguard]
    buster: null
  fedora: [wireguard-tools]
  gentoo: [net-vpn/wireguard-tools]
  nixos: [wireguard-tools]
  rhel: [wireguard-tools]
  ubuntu:
    '*': [wireguard]
    bionic: null
wireless-tools:
  arch: [wireless_tools]
  debian: [wireless-tools]
  fedora: [wireless-tools]
  gentoo: [net-wireless/wireless-tools]
  nixos: [wirelesstools]
  ubuntu: [wireless-tools]
wireshark:
  arch: [wireshark-qt]
  debian: [wireshark]
  fedora: [wireshark]
  gentoo: [net-analyzer/wireshark]
  nixos: [wireshark]
  openembedded: [wireshark@meta-networking]
  ubuntu: [wireshark]
wireshark-common:
  arch: [wireshark-cli]
  debian: [wireshark-common]
  fedora: [wireshark-cli]
  nixos: [wireshark-cli]
  ubuntu: [wireshark-common]
wkhtmltopdf:
  debian: [wkhtmltopdf]
  fedora: [wkhtmltopdf]
  gentoo: [media-gfx/wkhtmltopdf]
  nixos: [wkhtmltopdf]
  ubuntu: [wkhtmltopdf]
wmctrl:
  arch: [wmctrl]
  debian: [wmctrl]
  fedora: [wmctrl]
  gentoo: [x11-misc/wmctrl]
  nixos: [wmctrl]
  opensuse: [wmctrl]
  rhel: [wmctrl]
  ubuntu: [wmctrl]
workrave:
  arch: [workrave]
  debian: [workrave]
  fedora: [workrave]
  gentoo: [app-misc/workrave]
  nixos: [workrave]
  ubuntu: [workrave, workrave-data]
wx-common:
  arch: [wxwidgets-gtk3]
  debian: [wx-common]
  fedora: [wxGTK-devel]
  gentoo: [x11-libs/wxGTK]
  nixos: [wxGTK32]
  openembedded: [wxwidgets@meta-ros-common]
  rhel:
    '*': [wxGTK-devel]
    '8': [wxGTK3-devel]
  ubuntu: [wx-common]
wxwidgets:
  arch: [wxwidgets-gtk3]
  debian:
    '*': [libwxgtk3.2-dev]
    bullseye: [libwxgtk3.0-gtk3-dev]
    buster: [libwxgtk3.0-dev]
  fedora: [wxGTK-devel]
  freebsd: [wxgtk2]
  gentoo: [x11-libs/wxGTK]
  macports: [wxWidgets-python]
  nixos: [wxGTK32]
  openembedded: [wxwidgets@meta-ros-common]
  opensuse: [wxGTK-devel]
  rhel:
    '*': [wxGTK-devel]
    '8': [wxGTK3-devel]
  ubuntu:
    '*': [libwxgtk3.2-dev]
    bionic: [libwxgtk3.0-dev]
    focal: [libwxgtk3.0-gtk3-dev]
    jammy: [libwxgtk3.0-gtk3-dev]
x11proto-dri2-dev:
  arch: [xorgproto]
  debian: [x11proto-dri2-dev]
  fedora: [xorg-x11-proto-devel]
  ubuntu: [x11proto-dri2-dev]
x11proto-gl-dev:
  arch: [xorgproto]
  debian: [x11proto-gl-dev]
  fedora: [xorg-x11-proto-devel]
  ubuntu: [x11proto-gl-dev]
x11proto-print-dev:
  debian: [x11proto-print-dev]
  fedora: [xorg-x11-proto-devel]
  ubuntu: [x11proto-print-dev]
xclip:
  arch: [xclip]
  debian: [xclip]
  fedora: [xclip]
  gentoo: [x11-misc/xclip]
  nixos: [xclip]
  osx:
    homebrew:
      packages: [xclip]
  rhel: [xclip]
  ubuntu: [xclip]
xdg-utils:
  alpine: [xdg-utils]
  arch: [xdg-utils]
  debian: [xdg-utils]
  fedora: [xdg-utils]
  gentoo: [x11-misc/xdg-utils]
  nixos: [xdg-utils]
  openembedded: [xdg-utils@openembedded-core]
  opensuse: [xdg-utils]
  rhel: [xdg-utils]
  ubuntu: [xdg-utils]
xdotool:
  arch: [xdotool]
  debian: [xdotool]
  fedora: [xdotool]
  gentoo: [x11-misc/xdotool]
  nixos: [xdotool]
  ubuntu: [xdotool]
xerces:
  arch: [xerces-c]
  debian: [libxerces-c-dev]
  fedora: [xerces-c]
  gentoo: [dev-libs/xerces-c]
  nixos: [xercesc]
  ubuntu: [libxerces-c-dev]
xfont-server:
  debian: [xfs]
  fedora: [libXfont]
  gentoo: [x11-libs/libXfont]
xfonts-100dpi:
  debian: [xfonts-100dpi]
  fedora: [xorg-x11-fonts-100dpi]
  gentoo: [media-fonts/font-adobe-100dpi, media-fonts/font-bh-100dpi, media-fonts/font-bh-lucidatypewriter-100dpi, media-fonts/font-bitstream-100dpi]
  nixos: [font-adobe-100dpi, font-bh-100dpi, font-bh-lucidatypewriter-100dpi, font-bitstream-100dpi]
  ubuntu: [xfonts-100dpi]
xfonts-75dpi:
  debian: [xfonts-75dpi]
  fedora: [xorg-x11-fonts-100dpi]
  gentoo: [media-fonts/font-adobe-75dpi, media-fonts/font-bh-75dpi, media-fonts/font-bh-lucidatypewriter-75dpi, media-fonts/font-bitstream-75dpi]
  nixos: [font-adobe-75dpi, font-bh-75dpi, font-bh-lucidatypewriter-75dpi, font-bitstream-75dpi]
  ubuntu: [xfonts-75dpi]
xpath-perl:
  arch: [perl-xml-xpath]
  debian: [libxml-xpath-perl]
  fedora: [perl-XML-XPath]
  gentoo: [dev-perl/XML-XPath]
  macports: [p5-xml-xpath]
  nixos: [perlPackages.XMLXPath]
  ubuntu: [libxml-xpath-perl]
xsimd:
  alpine: [xsimd]
  arch: [xsimd]
  debian:
    '*': [libxsimd-dev]
    bullseye: null
    buster: null
  fedora: [xsimd-devel]
  gentoo: [dev-cpp/xsimd]
  nixos: [xsimd]
  openembedded: [xsimd@meta-ros2]
  rhel:
    '*': [xsimd-devel]
    '7': null
  ubuntu:
    '*': [libxsimd-dev]
    bionic: null
    focal: null
xsltproc:
  arch: [libxslt]
  debian: [xsltproc]
  fedora: [libxslt]
  gentoo: [dev-libs/libxslt]
  nixos: [libxslt]
  ubuntu: [xsltproc]
xtensor:
  debian: [libxtensor-dev]
  fedora: [xtensor-devel]
  nixos: [xtensor]
  openembedded: [xtensor@meta-ros2]
  rhel:
    '*': [xtensor-devel]
    '8': null
  ubuntu:
    '*': [libxtensor-dev]
    focal: null
xterm:
  arch: [xterm]
  debian: [xterm]
  fedora: [xterm]
  gentoo: [x11-terms/xterm]
  nixos: [xterm]
  openembedded: [xterm@meta-oe]
  rhel: [xterm]
  ubuntu: [xterm]
xulrunner-1.9.2:
  debian: []
  ubuntu:
    karmic: [xulrunner-1.9.2]
xulrunner-dev:
  debian: [libv8-dev]
  ubuntu: [libv8-dev]
xvfb:
  arch: [xorg-server-xvfb]
  debian: [xvfb]
  fedora: [xorg-x11-server-Xvfb]
  gentoo: [x11-misc/xvfb-run]
  nixos: [xorg.xorgserver]
  rhel: [xorg-x11-server-Xvfb]
  ubuntu: [xvfb]
xz-utils:
  arch: [xz]
  debian: [xz-utils]
  fedora: [xz]
  gentoo: [app-arch/xz-utils]
  nixos: [xz]
  ubuntu: [xz-utils]
yaml:
  alpine: [yaml-dev]
  arch: [libyaml]
  debian: [libyaml-dev]
  fedora: [libyaml]
  freebsd: [libyaml]
  gentoo: [dev-libs/libyaml]
  macports: [libyaml]
  nixos: [libyaml]
  openembedded: [libyaml@openembedded-core]
  rhel: [libyaml-devel]
  ubuntu: [libyaml-dev]
yaml-cpp:
  alpine: [yaml-cpp-dev]
  arch: [yaml-cpp]
  debian: [libyaml-cpp-dev]
  fedora: [yaml-cpp-devel]
  freebsd: [yaml-cpp]
  gentoo: [dev-cpp/yaml-cpp]
  macports: [yaml-cpp]
  nixos: [yaml-cpp]
  openembedded: [yaml-cpp@meta-ros-common]
  opensuse: [yaml-cpp-devel]
  rhel: [yaml-cpp-devel]
  slackware: [yaml-cpp]
  ubuntu: [libyaml-cpp-dev]
yamllint:
  alpine: [yamllint]
  arch: [yamllint]
  debian: [yamllint]
  fedora: [yamllint]
  gentoo: [dev-util/yamllint]
  nixos: [yamllint]
  osx:
    homebrew:
      packages: [yamllint]
  rhel: [yamllint]
  ubuntu: [yamllint]
yarn:
  alpine: [yarn]
  arch: [yarn]
  debian: [yarnpkg]
  fedora: [yarnpkg]
  gentoo: [sys-apps/yarn]
  macports: [yarn]
  nixos: [yarn]
  ubuntu:
    '*': [yarnpkg]
    bionic: null
yasm:
  arch: [yasm]
  debian: [yasm]
  fedora: [yasm]
  gentoo: [dev-lang/yasm]
  nixos: [yasm]
  ubuntu: [yasm]
zbar:
  arch: [zbar]
  debian: [libzbar-dev]
  fedora: [zbar-devel]
  gentoo: [media-gfx/zbar]
  nixos: [zbar]
  openembedded: [zbar@meta-oe]
  rhel: [zbar-devel]
  ubuntu: [libzbar-dev]
zenity:
  arch: [zenity]
  debian: [zenity]
  fedora: [zenity]
  gentoo: [gnome-extra/zenity]
  nixos: [gnome.zenity]
  openembedded: [zenity@meta-gnome]
  ubuntu: [zenity]
zeromq3:
  arch: [zeromq]
  debian: [libzmq5]
  fedora: [zeromq]
  gentoo: [net-libs/zeromq]
  nixos: [zeromq]
  ubuntu: [libzmq5]
zip:
  arch: [zip]
  debian: [zip]
  fedora: [zip]
  gentoo: [app-arch/zip]
  nixos: [zip]
  openembedded: [zip@openembedded-core]
  ubuntu: [zip]
zlib:
  alpine: [zlib-dev]
  arch: [zlib]
  cygwin: [zlib]
  debian: [zlib1g-dev]
  fedora: [zlib-devel]
  freebsd: [builtin]
  gentoo: [sys-libs/zlib]
  macports: [zlib]
  nixos: [zlib]
  openembedded: [zlib@openembedded-core]
  opensuse: [zlib-devel]
  rhel: [zlib-devel]
  slackware:
    slackpkg:
      packages: [zlib]
  ubuntu: [zlib1g-dev]
zsh:
  alpine: [zsh]
  arch: [zsh]
  debian: [zsh]
  fedora: [zsh]
  freebsd: [zsh]
  gentoo: [shells/zsh]
  macports: [zsh]
  nixos: [zsh]
  openembedded: [zsh@meta-oe]
  opensuse: [zsh]
  rhel: [zsh]
  ubuntu: [zsh]
zziplib:
  arch: [zziplib]
  debian: [libzzip-dev]
  fedora: [zziplib-devel]
  freebsd: [zziplib]
  gentoo: [dev-libs/zziplib]
  macports: [libzzip]
  nixos: [zziplib]
  openembedded: [zziplib@meta-ros-common]
  opensuse: [zziplib-devel]
  rhel: [zziplib-devel]
  ubuntu: [libzzip-dev]
