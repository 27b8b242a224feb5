# data/scene sources (part of easel_data)
