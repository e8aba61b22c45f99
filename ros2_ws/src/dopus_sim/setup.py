from glob import glob

from setuptools import find_packages, setup

package_name = "dopus_sim"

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
    description="Duplex ultrasound simulator of virtual volunteers and the frame-grabber node of DopUS.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "frame_grabber = dopus_sim.nodes.frame_grabber:main",
        ],
    },
)
