# drivers/: small interfaces (drivers/include), STM32F405 implementations (drivers/stm32,
# firmware build only) and RAM fakes (drivers/fake, host build only).
