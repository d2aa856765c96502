from setuptools import find_packages, setup

package_name = 'arc_tvc_core'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    # Data files are read with importlib.resources from the package itself.
    package_data={package_name: ['data/*.*']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='arc-tvc developers',
    maintainer_email='dev@arc-tvc.invalid',
    description=(
        'The vehicle contract of arc-tvc shared by simulator and controllers (vehicle data, '
        'limits, measurement, schedule, paths, faults, validation, config, QP backends).'
    ),
    license='Apache-2.0',
)
