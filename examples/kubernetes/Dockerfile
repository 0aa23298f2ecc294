# fabricgen in a container, for render-indexed-job.yaml. Build at the
# repository root:
#   docker build -f examples/kubernetes/Dockerfile -t fabricgen:0.1.0 .
FROM rust:1.88-bookworm AS build
WORKDIR /src
COPY . .
RUN cargo build --release --locked --bin fabricgen

FROM debian:bookworm-slim
COPY --from=build /src/target/release/fabricgen /usr/local/bin/fabricgen
ENTRYPOINT []
CMD ["fabricgen", "--help"]
