"""Taking a creature out of gaitforge: its walk as glTF, its policy as ONNX, a 3-D replay for the report.

``episode`` records one deterministic episode's body poses; ``gltf`` writes and reads them as a glTF 2.0
animation; ``onnx_export`` writes the final policy as one ONNX graph; ``replay`` is the report's three.js player.
"""
