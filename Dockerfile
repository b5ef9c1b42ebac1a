# OrthoGait service image. Build: buildah bud -t orthogait . (or docker build -t orthogait .)
# Stage 1 builds the service with the same set-up script as README's run command (tools/setup.sh
# service: no tests); stage 2 is Debian 12 slim with only the runtime libraries, the binary and the
# page.
FROM debian:12 AS build
WORKDIR /src
COPY . .
RUN bash tools/setup.sh service \
 && strip build/bin/orthogait build/bin/orthogait-serve \
 && strip --strip-unneeded build/bin/libog_cmaes.so

FROM debian:12-slim
# The shared libraries the service links (ldd build/bin/orthogait-serve): NLopt, SLEEF, cpp-httplib
# (with OpenSSL, zlib, brotli), hiredis, pugixml; libstdc++ comes with the base image. pagmo (with
# TBB and Boost.Serialization) for the CMA-ES module, libog_cmaes.so, which the binary loads from
# ../lib/orthogait only when a fit asks for cmaes (core/cmaes_module.hpp).
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libnlopt0 libsleef3 libcpp-httplib0.11 libhiredis0.14 libpugixml1v5 libssl3 libbrotli1 zlib1g \
      libpagmo8 \
 && apt-get clean \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin /var/log/apt /var/log/dpkg.log \
 && useradd --system --uid 10001 --no-create-home --shell /usr/sbin/nologin orthogait
COPY --from=build /src/build/bin/orthogait /src/build/bin/orthogait-serve /usr/local/bin/
COPY --from=build /src/build/bin/libog_cmaes.so /usr/local/lib/orthogait/
COPY --from=build /src/web/index.html /src/web/app.js /src/web/style.css /opt/orthogait/web/
COPY --from=build /src/web/vendor /opt/orthogait/web/vendor
COPY --from=build /src/web/samples /opt/orthogait/web/samples
USER 10001:10001
EXPOSE 8080
# No curl in the image: bash's /dev/tcp asks /healthz.
HEALTHCHECK --interval=10s --timeout=3s --start-period=5s \
  CMD ["bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/8080 && printf 'GET /healthz HTTP/1.0\\r\\n\\r\\n' >&3 && head -1 <&3 | grep -q ' 200 '"]
# All interfaces inside the container; compute threads from the container's CPU quota (no
# --threads). Add --job-store redis://redis:6379 for several replicas.
ENTRYPOINT ["/usr/local/bin/orthogait", "serve", "--host", "0.0.0.0", "--port", "8080", "--web-root", "/opt/orthogait/web"]
