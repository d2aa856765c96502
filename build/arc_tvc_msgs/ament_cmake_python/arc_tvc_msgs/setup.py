from setuptools import find_packages
from setuptools import setup

setup(
    name='arc_tvc_msgs',
    version='0.1.0',
    packages=find_packages(
        include=('arc_tvc_msgs', 'arc_tvc_msgs.*')),
)
