# DopUS in a container: the same ./dopus bootstrap and pinned requirements as a bare checkout.
#   docker build -f docker/Dockerfile -t dopus .            (CPU)
#   docker build -f docker/Dockerfile -t dopus-gpu --build-arg TORCH_INDEX=https://download.pytorch.org/whl/cu128 .
#   docker run --rm dopus                                    (runs ./dopus test)
#   docker run --rm --gpus all dopus-gpu ./dopus doctor      (shows the GPU)
FROM python:3.11-slim-bookworm

# cmake + a C/C++ compiler build dopus_msgs; git gives training provenance
RUN apt-get update \
    && apt-get install -y --no-install-recommends cmake g++ make git \
    && rm -rf /var/lib/apt/lists/*

# torch==2.13.0 from this index: the CPU build by default (PyPI's default build is CUDA, several GB)
ARG TORCH_INDEX=https://download.pytorch.org/whl/cpu
ENV PIP_EXTRA_INDEX_URL=${TORCH_INDEX} \
    PYTHONUNBUFFERED=1

WORKDIR /dopus
# requirements first so the (slow) install layer is cached across source changes
COPY requirements.txt dopus ./
COPY ros2_ws/src/dopus_msgs ros2_ws/src/dopus_msgs
RUN ./dopus doctor || true
COPY . .
RUN ./dopus doctor

CMD ["./dopus", "test"]
