// The JSON Schema (2020-12) of the input document. It mirrors the reader in document.cpp;
// checks that need more than one value (strictly increasing keyframe times, segments sharing
// end points, surface rows of equal length, resource limits) are the reader's alone.
#include "flightpath/io/document.hpp"

namespace flightpath {

const char* input_schema() noexcept {
  return R"json({
  "$schema": "https://json-schema.org/draft/2020-12/schema",
  "$id": "https://flightpath.dev/schema/input-1.json",
  "title": "flightpath input document",
  "description": "Keyframes, explicit Bezier segments, or a Bezier surface patch. Beyond this schema the reader also checks: keyframe times all present and strictly increasing (and feasible under the timing limits), consecutive segments sharing end points, surface rows of equal length, and sample counts within --max-samples.",
  "$defs": {
    "vec3": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3},
    "unit_interval": {"type": "number", "minimum": -1, "maximum": 1},
    "keyframe": {
      "oneOf": [
        {"$ref": "#/$defs/vec3"},
        {
          "type": "object",
          "required": ["position"],
          "additionalProperties": false,
          "properties": {
            "position": {"$ref": "#/$defs/vec3"},
            "time": {"type": "number"},
            "roll": {"type": "number"},
            "tangent": {"$ref": "#/$defs/vec3"},
            "tangent_in": {"$ref": "#/$defs/vec3"},
            "tangent_out": {"$ref": "#/$defs/vec3"},
            "tension": {"$ref": "#/$defs/unit_interval"},
            "continuity": {"$ref": "#/$defs/unit_interval"},
            "bias": {"$ref": "#/$defs/unit_interval"}
          }
        }
      ]
    },
    "keyframes": {"type": "array", "minItems": 1, "items": {"$ref": "#/$defs/keyframe"}},
    "strategy": {
      "enum": ["naive", "cross", "bisect", "bisect-limited", "catmull-rom", "kochanek-bartels",
               "natural"]
    },
    "tangents": {
      "oneOf": [
        {"$ref": "#/$defs/strategy"},
        {
          "type": "object",
          "additionalProperties": false,
          "properties": {
            "strategy": {"$ref": "#/$defs/strategy"},
            "scale": {"type": "number", "minimum": 0, "maximum": 1000},
            "alpha": {"type": "number", "minimum": 0, "maximum": 1},
            "ends": {"enum": ["natural", "clamped"]}
          }
        }
      ]
    },
    "sampling": {
      "type": "object",
      "additionalProperties": false,
      "properties": {
        "mode": {"enum": ["parameter", "arclength", "time"]},
        "count": {"type": "integer", "minimum": 2},
        "spacing": {"type": "number", "exclusiveMinimum": 0},
        "per_segment": {"type": "integer", "minimum": 1},
        "fps": {"type": "number", "exclusiveMinimum": 0}
      },
      "not": {"required": ["count", "spacing"]}
    },
    "timing": {
      "type": "object",
      "additionalProperties": false,
      "properties": {
        "speed": {"type": "number", "exclusiveMinimum": 0},
        "duration": {"type": "number", "exclusiveMinimum": 0},
        "ease": {"enum": ["none", "in", "out", "in-out"]},
        "ease_time": {"type": "number", "exclusiveMinimum": 0},
        "ease_fraction": {"type": "number", "exclusiveMinimum": 0, "maximum": 0.5},
        "max_speed": {"type": "number", "exclusiveMinimum": 0},
        "max_accel": {"type": "number", "exclusiveMinimum": 0}
      },
      "not": {"required": ["speed", "duration"]}
    },
    "frames": {
      "type": "object",
      "additionalProperties": false,
      "properties": {
        "mode": {"enum": ["none", "frenet", "rmf", "up", "bank"]},
        "up": {"$ref": "#/$defs/vec3"},
        "max_bank": {"type": "number", "minimum": 0, "maximum": 89},
        "gravity": {"type": "number", "exclusiveMinimum": 0}
      }
    },
    "segment": {"type": "array", "minItems": 1, "maxItems": 256, "items": {"$ref": "#/$defs/vec3"}},
    "surface": {
      "type": "object",
      "required": ["points"],
      "additionalProperties": false,
      "properties": {
        "points": {
          "type": "array", "minItems": 1, "maxItems": 256,
          "items": {"type": "array", "minItems": 1, "maxItems": 256,
                    "items": {"$ref": "#/$defs/vec3"}}
        },
        "resolution": {
          "type": "array", "minItems": 2, "maxItems": 2,
          "items": {"type": "integer", "minimum": 2, "maximum": 4096}
        }
      }
    }
  },
  "oneOf": [
    {"$ref": "#/$defs/keyframes"},
    {
      "type": "object",
      "additionalProperties": false,
      "properties": {
        "keyframes": {"$ref": "#/$defs/keyframes"},
        "closed": {"type": "boolean"},
        "tangents": {"$ref": "#/$defs/tangents"},
        "timing": {"$ref": "#/$defs/timing"},
        "frames": {"$ref": "#/$defs/frames"},
        "sampling": {"$ref": "#/$defs/sampling"}
      },
      "required": ["keyframes"]
    },
    {
      "type": "object",
      "additionalProperties": false,
      "properties": {
        "segments": {"type": "array", "minItems": 1, "items": {"$ref": "#/$defs/segment"}},
        "closed": {"type": "boolean"},
        "timing": {"$ref": "#/$defs/timing"},
        "frames": {"$ref": "#/$defs/frames"},
        "sampling": {"$ref": "#/$defs/sampling"}
      },
      "required": ["segments"]
    },
    {
      "type": "object",
      "additionalProperties": false,
      "properties": {"surface": {"$ref": "#/$defs/surface"}},
      "required": ["surface"]
    }
  ]
}
)json";
}

}  // namespace flightpath
