# easel_reference
