# hmd_ros on Debian 12: the same install script as a bare machine, then the workspace build.
#   docker build -f docker/Dockerfile -t hmd_ros .
#   docker run --rm hmd_ros            # runs the demo
#   docker run --rm hmd_ros make test
FROM debian:bookworm
ENV DEBIAN_FRONTEND=noninteractive LANG=C.UTF-8 LC_ALL=C.UTF-8
WORKDIR /hmd_ros
COPY scripts/install-deps scripts/install-deps
RUN bash scripts/install-deps && rm -rf /var/lib/apt/lists/*
COPY . .
RUN make build
CMD ["make", "demo"]
