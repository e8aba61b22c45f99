from glob import glob

from setuptools import find_packages, setup

package_name = "dopus_mapping"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*.yaml")),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="DopUS developers",
    maintainer_email="dev@dopus.dev",
    description="3D compounding of vessel masks and MCAP record/replay of DopUS.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "compounding = dopus_mapping.nodes.compounding:main",
            "recorder = dopus_mapping.nodes.recorder:main",
            "replay = dopus_mapping.nodes.replay:main",
        ],
    },
)
