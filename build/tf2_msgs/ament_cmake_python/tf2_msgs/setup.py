from setuptools import find_packages
from setuptools import setup

setup(
    name='tf2_msgs',
    version='0.36.4',
    packages=find_packages(
        include=('tf2_msgs', 'tf2_msgs.*')),
)
