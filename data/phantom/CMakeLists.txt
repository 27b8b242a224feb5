# data/phantom sources (part of easel_data)
