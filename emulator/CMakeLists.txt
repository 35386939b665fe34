# The emulator layer, one target per part (emulator/README.md): the firmware core is its own
# target so the compiler enforces what the core may use (protocol and its hardware boundary only:
# no Box2D, no OS), as on the STM32; the plant implements that boundary without the core's
# sources, so a host process can serve it to a core running elsewhere.
add_subdirectory(firmware)   # hil_firmware: portable firmware core; hil_firmware_hardware: its boundary
add_subdirectory(plant)      # hil_plant: motors, battery, sensors, Box2D chassis, plant and map files
add_subdirectory(assembly)   # hil_emulator: plant + core + simulated clock + link queues
add_subdirectory(app)        # hilemu: the emulator as a standalone real-time process
